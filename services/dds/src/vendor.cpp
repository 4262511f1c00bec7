// Vendor, domain and network selection, and the participant factory.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <mutex>
#include <string>

#include "mpcg/common/input_error.hpp"
#include "mpcg/dds/participant.hpp"
#include "vendor_factories.hpp"

namespace mpcg::dds {
namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

const char* env(const char* name) {
  const char* value = std::getenv(name);
  return (value != nullptr && value[0] != '\0') ? value : nullptr;
}

}  // namespace

Vendor parse_vendor(const std::string& text, const std::string& field) {
  const std::string name = lower(text);
  if (name == "cyclone" || name == "cyclonedds") return Vendor::kCyclone;
  if (name == "fastdds" || name == "fast-dds" || name == "fastrtps") return Vendor::kFastDds;
  throw InputError(field, "unknown DDS vendor '" + text + "', expected cyclone or fastdds");
}

const char* to_string(Vendor vendor) {
  return vendor == Vendor::kCyclone ? "cyclone" : "fastdds";
}

Vendor default_vendor() {
  const char* value = env("MPCG_DDS_VENDOR");
  return value != nullptr ? parse_vendor(value, "MPCG_DDS_VENDOR") : Vendor::kCyclone;
}

int parse_domain(const std::string& text, const std::string& field) {
  std::size_t used = 0;
  long value = -1;
  try {
    value = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw InputError(field, "expected a DDS domain id 0.." + std::to_string(kMaxDomainId) +
                                ", got '" + text + "'");
  }
  if (value < 0 || value > kMaxDomainId) {
    throw InputError(field, "DDS domain id must be in 0.." + std::to_string(kMaxDomainId) +
                                ", got " + std::to_string(value));
  }
  return static_cast<int>(value);
}

int default_domain() {
  const char* value = env("MPCG_DDS_DOMAIN");
  return value != nullptr ? parse_domain(value, "MPCG_DDS_DOMAIN") : 0;
}

Network parse_network(const std::string& text, const std::string& field) {
  const std::string name = lower(text);
  if (name == "loopback" || name == "lo") return Network::kLoopback;
  if (name == "default" || name == "vendor") return Network::kVendorDefault;
  throw InputError(field, "unknown DDS network '" + text + "', expected loopback or default");
}

const char* to_string(Network network) {
  return network == Network::kLoopback ? "loopback" : "default";
}

ParticipantOptions ParticipantOptions::from_environment() {
  ParticipantOptions options;
  if (const char* value = env("MPCG_DDS_NETWORK")) {
    options.network = parse_network(value, "MPCG_DDS_NETWORK");
  }
  return options;
}

std::string cyclone_loopback_config() {
  return cyclone_network_config("127.0.0.1", {"127.0.0.1"});
}

std::shared_ptr<Participant> make_participant(Vendor vendor, int domain_id,
                                              const ParticipantOptions& options) {
  if (domain_id < 0 || domain_id > kMaxDomainId) {
    throw InputError("domain", "DDS domain id must be in 0.." + std::to_string(kMaxDomainId) +
                                   ", got " + std::to_string(domain_id));
  }
  validate(options.timing);
  if (options.name.empty()) throw InputError("participant.name", "must not be empty");
  if (options.security.enabled()) options.security.check("secure");
  QosProfile partitions;
  partitions.partitions = options.partitions;
  validate(partitions);
  // One at a time: a new Cyclone domain's sockets are told apart by having
  // opened while it was made, and a Fast DDS participant picks the first
  // free participant index; neither may race another participant's
  // creation.
  static std::mutex creating;
  std::lock_guard<std::mutex> one_at_a_time(creating);
  switch (vendor) {
    case Vendor::kCyclone:
      return detail::make_cyclone_participant(domain_id, options);
    case Vendor::kFastDds:
      return detail::make_fastdds_participant(domain_id, options);
  }
  throw InputError("dds", "unknown vendor");
}

}  // namespace mpcg::dds
