import json,os,sys,statistics as st
# The table of docs/results/README.md ("Following the path"): python3 table.py docs/results/pursuit/evals
base=sys.argv[1]
def se(x): return st.stdev(x)/len(x)**0.5
print('| method | seeds | episodes | velocity, start heading (m/s) | with pursuit | world-x in 20 s, start heading (m) | with pursuit | put-backs per 20 s, start heading (by seed) | with pursuit |')
print('| --- | --- | --- | --- | --- | --- | --- | --- | --- |')
for S in ['500','1000']:
  for m in ['aprl','non_adaptive','no_reg','restricted']:
    cells={}
    for L in ['0','2']:
      vs=[];pr=[];ds=[]
      for s in range(5):
        j=json.load(open(f'{base}/set_e{S}_L{L}/{m}_s{s}.json'))
        vs.append(j['forward_velocity_mps']['mean']); ds.append(j['drifts']['mean']); pr.append(st.mean(e['progress_m'] for e in j['episodes']))
      cells[L]=(f"{st.mean(vs):.3f} ± {se(vs):.3f}", f"{st.mean(pr):.2f}", f"{st.mean(ds):.2f} ({', '.join('%.1f'%d for d in ds)})")
    print(f"| `{m}` | 0–4 | {S}–{int(S)+2} | {cells['0'][0]} | {cells['2'][0]} | {cells['0'][1]} | {cells['2'][1]} | {cells['0'][2]} | {cells['2'][2]} |")
