// A UDP socket for the Go1 link (the driver on one side, the emulator on the other): bind, send to a peer,
// and receive with a timeout, without exceptions on the hot path.
#pragma once

#include <netinet/in.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace aprl {

class UdpSocket {
 public:
  // Binds to `local_port` on every interface (0: a free port); throws std::runtime_error naming the port.
  explicit UdpSocket(uint16_t local_port);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  // Where Send goes; throws std::runtime_error for a host that is not an IPv4 address.
  void SetPeer(const std::string& host, uint16_t port);
  // Makes the sender of the last received datagram the peer (the emulator answers whoever commands it).
  void ReplyToLastSender() {
    peer_ = last_sender_;
    has_peer_ = true;
  }
  bool has_peer() const { return has_peer_; }
  // Sends one datagram to the peer; false when there is no peer or the kernel refused it.
  bool Send(std::span<const uint8_t> bytes);
  // Waits up to `timeout_s` (0: only what is already there) for one datagram; its size, or nullopt. A
  // datagram longer than `buffer` is reported with its full length (and cut), so it can be refused.
  std::optional<size_t> Receive(std::span<uint8_t> buffer, double timeout_s);
  uint16_t local_port() const { return local_port_; }

 private:
  int fd_ = -1;
  uint16_t local_port_ = 0;
  sockaddr_in peer_{};
  sockaddr_in last_sender_{};
  bool has_peer_ = false;
};

}  // namespace aprl
