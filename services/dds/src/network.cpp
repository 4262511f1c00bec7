// The network between hosts: the interface and the unicast peers a
// participant uses (--interface, --peers), checked against this host, and
// the Cyclone configuration they make. Fast DDS's is built in
// fastdds_participant.cpp from the same options.
#include <arpa/inet.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <algorithm>
#include <string>
#include <vector>

#include "mpcg/common/input_error.hpp"
#include "mpcg/dds/participant.hpp"

namespace mpcg::dds {
namespace {

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

std::string to_text(const in_addr& address) {
  char text[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &address, text, sizeof text);
  return text;
}

/// The host's IPv4 interfaces, up or not.
struct HostInterface {
  NetworkInterface interface;
  bool up = false;
};
std::vector<HostInterface> host_interfaces() {
  std::vector<HostInterface> out;
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return out;
  for (const ifaddrs* entry = list; entry != nullptr; entry = entry->ifa_next) {
    if (entry->ifa_addr == nullptr || entry->ifa_addr->sa_family != AF_INET) continue;
    const auto* address = reinterpret_cast<const sockaddr_in*>(entry->ifa_addr);
    out.push_back(
        {{entry->ifa_name, to_text(address->sin_addr)}, (entry->ifa_flags & IFF_UP) != 0});
  }
  freeifaddrs(list);
  return out;
}

std::string describe(const std::vector<HostInterface>& interfaces) {
  std::string text;
  for (const HostInterface& entry : interfaces) {
    text += (text.empty() ? "" : ", ") + entry.interface.name + " " + entry.interface.address;
  }
  return text.empty() ? "none" : text;
}

bool looks_numeric(const std::string& text) {
  return text.find_first_not_of("0123456789.") == std::string::npos;
}

/// A unicast address a peer can have: not 0.0.0.0, multicast or broadcast.
bool unicast(const in_addr& address) {
  const std::uint32_t host = ntohl(address.s_addr);
  return host != 0 && host != 0xffffffffu && (host >> 28) != 0xe;
}

/// `host` as an IPv4 address; InputError(field) if it is none.
std::string resolve_host(const std::string& host, const std::string& field) {
  in_addr address{};
  if (inet_pton(AF_INET, host.c_str(), &address) == 1) {
    if (!unicast(address)) {
      throw InputError(field, "peer '" + host + "' is not a unicast IPv4 address");
    }
    return host;
  }
  // Digits and dots that are no address (1.2.3.999) are a typo, not a name
  // to ask the resolver about.
  if (looks_numeric(host)) {
    throw InputError(field, "peer '" + host + "' is not an IPv4 address");
  }
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  if (getaddrinfo(host.c_str(), nullptr, &hints, &found) != 0 || found == nullptr) {
    throw InputError(field, "peer '" + host + "' is neither an IPv4 address nor a known host name");
  }
  const std::string text = to_text(reinterpret_cast<const sockaddr_in*>(found->ai_addr)->sin_addr);
  freeaddrinfo(found);
  return text;
}

}  // namespace

NetworkInterface resolve_interface(const std::string& text, const std::string& field) {
  const std::string wanted = trim(text);
  const std::vector<HostInterface> interfaces = host_interfaces();
  for (const HostInterface& entry : interfaces) {
    if (entry.interface.name != wanted && entry.interface.address != wanted) continue;
    if (!entry.up) throw InputError(field, "interface '" + wanted + "' is down");
    return entry.interface;
  }
  throw InputError(field, "no interface named or addressed '" + wanted +
                              "' on this host (its IPv4 interfaces: " + describe(interfaces) + ")");
}

std::vector<std::string> resolve_peers(const std::string& text, const std::string& field) {
  std::vector<std::string> peers;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string host = trim(text.substr(start, comma - start));
    if (host.empty()) throw InputError(field, "expected HOST[,HOST...], got '" + text + "'");
    const std::string address = resolve_host(host, field);
    if (std::find(peers.begin(), peers.end(), address) == peers.end()) peers.push_back(address);
    start = comma + 1;
  }
  return peers;
}

std::string cyclone_network_config(const std::string& interface_address,
                                   const std::vector<std::string>& peers) {
  // Unicast discovery: AllowMulticast=false needs ParticipantIndex=auto
  // (0.10's default "none" picks random ports that peers cannot find) and
  // the peer list; Cyclone then probes the discovery ports of participant
  // indices 0..MaxAutoParticipantIndex on every peer.
  //
  // Receive buffers of 256 KiB instead of 1 MiB. Cyclone writes incoming
  // packets one after the other into its current receive buffer (one per
  // receive thread) and only replaces it when full; at one vehicle's traffic
  // (~1 kB/s) a 1 MiB buffer takes a quarter of an hour to fill, so every
  // process's resident memory rose steadily through a 10-minute run, then
  // fell back. 256 KiB bounds that saw-tooth and turns it within ~2 minutes.
  // The chunk size stays Cyclone's 128 KiB: a packet must fit in one chunk,
  // and Fast DDS sends datagrams of up to 64 KiB.
  std::string general;
  if (!interface_address.empty()) {
    general += "<Interfaces><NetworkInterface address=\"" + interface_address + "\"/></Interfaces>";
  }
  // A lease of 4 s instead of 10 s, announced every second: Fast DDS 2.9
  // notices a Cyclone participant's (or writer's) end only when its lease
  // runs out, and until then a Fast DDS reader of an exclusive topic can
  // stay with the gone writer (docs/dds.md, "Fast DDS does not notice").
  // Four announcements per lease keep it under load.
  std::string discovery =
      "<Discovery><LeaseDuration>4s</LeaseDuration><SPDPInterval>1s</SPDPInterval>";
  if (!peers.empty()) {
    general += "<AllowMulticast>false</AllowMulticast>";
    discovery += "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>" +
                 std::to_string(kMaxLocalParticipants - 1) + "</MaxAutoParticipantIndex><Peers>";
    std::vector<std::string> all = peers;
    if (!interface_address.empty() &&
        std::find(all.begin(), all.end(), interface_address) == all.end()) {
      all.push_back(interface_address);  // this host's other processes
    }
    for (const std::string& peer : all) discovery += "<Peer address=\"" + peer + "\"/>";
    discovery += "</Peers>";
  }
  discovery += "</Discovery>";
  return "<CycloneDDS><Domain id=\"any\">" +
         (general.empty() ? std::string() : "<General>" + general + "</General>") + discovery +
         "<Sizing><ReceiveBufferSize>256KiB</ReceiveBufferSize>"
         "<ReceiveBufferChunkSize>128KiB</ReceiveBufferChunkSize></Sizing>"
         "</Domain></CycloneDDS>";
}

}  // namespace mpcg::dds
