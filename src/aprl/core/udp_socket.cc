#include "aprl/core/udp_socket.h"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace aprl {

UdpSocket::UdpSocket(uint16_t local_port) {
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("UDP socket: ") + std::strerror(errno));
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_addr.s_addr = htonl(INADDR_ANY);
  local.sin_port = htons(local_port);
  if (bind(fd_, reinterpret_cast<sockaddr*>(&local), sizeof(local)) != 0) {
    const std::string reason = std::strerror(errno);
    close(fd_);
    throw std::runtime_error("cannot bind UDP port " + std::to_string(local_port) + ": " + reason);
  }
  socklen_t length = sizeof(local);
  getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &length);
  local_port_ = ntohs(local.sin_port);
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) close(fd_);
}

void UdpSocket::SetPeer(const std::string& host, uint16_t port) {
  sockaddr_in peer{};
  peer.sin_family = AF_INET;
  peer.sin_port = htons(port);
  if (inet_pton(AF_INET, host.c_str(), &peer.sin_addr) != 1) {
    throw std::runtime_error("'" + host + "' is not an IPv4 address");
  }
  peer_ = peer;
  has_peer_ = true;
}

bool UdpSocket::Send(std::span<const uint8_t> bytes) {
  if (!has_peer_) return false;
  const ssize_t n =
      sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&peer_), sizeof(peer_));
  return n == static_cast<ssize_t>(bytes.size());
}

std::optional<size_t> UdpSocket::Receive(std::span<uint8_t> buffer, double timeout_s) {
  pollfd p{fd_, POLLIN, 0};
  const int timeout_ms = timeout_s <= 0 ? 0 : static_cast<int>(std::ceil(timeout_s * 1000));
  if (poll(&p, 1, timeout_ms) <= 0) return std::nullopt;
  socklen_t length = sizeof(last_sender_);
  const ssize_t n = recvfrom(fd_, buffer.data(), buffer.size(), MSG_TRUNC,
                             reinterpret_cast<sockaddr*>(&last_sender_), &length);
  if (n < 0) return std::nullopt;
  return static_cast<size_t>(n);
}

}  // namespace aprl
