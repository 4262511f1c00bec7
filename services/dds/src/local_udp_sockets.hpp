// This process's UDP sockets and the ports they are bound to, read from
// Linux's /proc: which sockets a vendor opened while it created a domain.
#pragma once

#include <cstdint>
#include <map>
#include <set>

namespace mpcg::dds::detail {

/// The inodes of this process's open sockets (/proc/self/fd).
std::set<std::uint64_t> own_socket_inodes();

/// The local port of each UDP socket (IPv4 or IPv6) among `inodes`, from
/// /proc/self/net/udp and udp6; sockets of other kinds are left out.
std::map<std::uint64_t, std::uint32_t> udp_ports(const std::set<std::uint64_t>& inodes);

/// A UDP socket bound to `port` on every IPv4 address, without
/// SO_REUSEADDR, so that the kernel gives the port to no other socket while
/// this one lives. held() is false if the port could not be bound.
class PortHold {
 public:
  explicit PortHold(std::uint32_t port);
  ~PortHold();
  PortHold(PortHold&& other) noexcept;
  PortHold& operator=(PortHold&&) = delete;
  PortHold(const PortHold&) = delete;
  PortHold& operator=(const PortHold&) = delete;
  bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

}  // namespace mpcg::dds::detail
