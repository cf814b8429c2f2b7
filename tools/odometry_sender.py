#!/usr/bin/env python3
"""Sends a tracker's trunk pose to `aprl robot` as its odometry stream (real.odometry_port).

Pipe it one line per sample from your tracker's SDK: "t x y z qw qx qy qz": the tracker's time (s), the trunk's
position (m, world frame, z up) and its orientation (quaternion, trunk to world; x forward, y left, z up).
--demo N sends N seconds of a trunk walking along +x at 0.5 m/s, 100 samples/s. The datagram is documented in
docs/real_robot.md ("Odometry"); set real.odometry_from_pose = false and bit 0 to send velocities instead.
"""
import argparse, socket, struct, sys, time

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--host", default="127.0.0.1", help="the computer running `aprl robot`")
parser.add_argument("--port", type=int, default=9870, help="its real.odometry_port")
parser.add_argument("--demo", type=float, metavar="SECONDS", help="send a trunk walking at 0.5 m/s")
args = parser.parse_args()
sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
POSE_VALID = 2  # fields: bit 1 = the pose is valid, bit 0 = the velocity is valid

def send(sequence, t, pose):
    packet = struct.pack("<4sIdI3f3f4f", b"AOD1", sequence, t, POSE_VALID, 0, 0, 0, *pose)
    sock.sendto(packet, (args.host, args.port))

if args.demo:
    for k in range(int(args.demo * 100)):
        send(k, k / 100, (0.005 * k, 0, 0.3, 1, 0, 0, 0))
        time.sleep(0.01)
else:
    for k, line in enumerate(iter(sys.stdin.readline, "")):
        t, *pose = (float(v) for v in line.split())
        send(k, t, pose)
