#include "local_udp_sockets.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

namespace mpcg::dds::detail {
namespace {

namespace fs = std::filesystem;

/// "socket:[12345]" -> 12345; 0 for any other link target.
std::uint64_t socket_inode(const std::string& target) {
  const std::string prefix = "socket:[";
  if (target.compare(0, prefix.size(), prefix) != 0 || target.back() != ']') return 0;
  return std::stoull(target.substr(prefix.size(), target.size() - prefix.size() - 1));
}

/// One /proc/net/udp table: "sl local_address rem_address st tx:rx tr:tm
/// retrnsmt uid timeout inode ...", the local address as HEXADDR:HEXPORT.
void read_udp_table(const char* path, const std::set<std::uint64_t>& inodes,
                    std::map<std::uint64_t, std::uint32_t>& ports) {
  std::ifstream table(path);
  std::string line;
  std::getline(table, line);  // the header
  while (std::getline(table, line)) {
    std::istringstream fields(line);
    std::string slot, local, remote, state, queues, timer, retransmits, uid, timeout;
    std::uint64_t inode = 0;
    fields >> slot >> local >> remote >> state >> queues >> timer >> retransmits >> uid >>
        timeout >> inode;
    const std::size_t colon = local.rfind(':');
    if (!fields || colon == std::string::npos || inodes.count(inode) == 0) continue;
    ports[inode] = static_cast<std::uint32_t>(std::stoul(local.substr(colon + 1), nullptr, 16));
  }
}

}  // namespace

std::set<std::uint64_t> own_socket_inodes() {
  std::set<std::uint64_t> inodes;
  std::error_code error;
  for (const fs::directory_entry& fd : fs::directory_iterator("/proc/self/fd", error)) {
    std::error_code link_error;
    const fs::path target = fs::read_symlink(fd.path(), link_error);
    if (link_error) continue;  // closed since the listing
    if (const std::uint64_t inode = socket_inode(target.string())) inodes.insert(inode);
  }
  return inodes;
}

std::map<std::uint64_t, std::uint32_t> udp_ports(const std::set<std::uint64_t>& inodes) {
  std::map<std::uint64_t, std::uint32_t> ports;
  read_udp_table("/proc/self/net/udp", inodes, ports);
  read_udp_table("/proc/self/net/udp6", inodes, ports);
  return ports;
}

PortHold::PortHold(std::uint32_t port) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) return;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_ANY);
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

PortHold::~PortHold() {
  if (fd_ >= 0) ::close(fd_);
}

PortHold::PortHold(PortHold&& other) noexcept : fd_(other.fd_) {
  other.fd_ = -1;
}

}  // namespace mpcg::dds::detail
