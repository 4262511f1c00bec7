// DDS Security files: the --secure DIR layout, the checks, and Cyclone's
// <Security> configuration block (Fast DDS's properties are set in
// fastdds_participant.cpp).
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "mpcg/common/input_error.hpp"
#include "mpcg/dds/participant.hpp"

namespace mpcg::dds {
namespace {

namespace fs = std::filesystem;

bool readable(const std::string& path) {
  std::error_code error;
  return fs::is_regular_file(path, error) && std::ifstream(path).good();
}

std::string xml_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string file_uri(const std::string& path) {
  return "file:" + fs::absolute(path).lexically_normal().string();
}

/// Where the Debian package keeps Cyclone's security plugins (they are not
/// on the loader's path): the directory CMake found, else the usual ones.
/// Empty: leave it to the loader's search path.
std::string cyclone_plugin_dir() {
  std::vector<std::string> candidates;
#ifdef MPCG_CYCLONE_SECURITY_DIR
  candidates.emplace_back(MPCG_CYCLONE_SECURITY_DIR);
#endif
  candidates.insert(candidates.end(),
                    {"/usr/lib/x86_64-linux-gnu/libddsc0debian",
                     "/usr/lib/aarch64-linux-gnu/libddsc0debian", "/usr/local/lib", "/usr/lib"});
  for (const std::string& dir : candidates) {
    if (readable(dir + "/libdds_security_auth.so")) return dir;
  }
  return {};
}

}  // namespace

void SecurityFiles::check(const std::string& field) const {
  const std::pair<const char*, const std::string*> files[] = {
      {"identity CA", &identity_ca}, {"identity certificate", &identity_certificate},
      {"private key", &private_key}, {"permissions CA", &permissions_ca},
      {"governance", &governance},   {"permissions", &permissions},
  };
  for (const auto& [what, path] : files) {
    if (path->empty()) throw InputError(field, std::string(what) + " file not given");
    if (!readable(*path)) {
      throw InputError(field, std::string(what) + " file missing or unreadable: " + *path);
    }
  }
}

SecurityFiles SecurityFiles::from_directory(const std::string& dir, const std::string& identity,
                                            Vendor vendor, const std::string& field) {
  std::error_code error;
  if (!fs::is_directory(dir, error)) throw InputError(field, "no such directory: " + dir);
  if (identity.empty()) throw InputError(field, "empty identity name");
  const fs::path base(dir);
  // A vendor's own certificate first: the test CA issues one per vendor so
  // that every cross-vendor handshake starts on the Cyclone side.
  fs::path cert = base / (identity + "." + to_string(vendor) + ".cert");
  fs::path key = base / (identity + "." + to_string(vendor) + ".key");
  if (!fs::exists(cert, error)) {
    cert = base / (identity + ".cert");
    key = base / (identity + ".key");
  }
  SecurityFiles files;
  files.identity_ca = (base / "identity_ca.pem").string();
  files.identity_certificate = cert.string();
  files.private_key = key.string();
  files.permissions_ca = (base / "permissions_ca.pem").string();
  files.governance = (base / "governance.p7s").string();
  files.permissions = (base / ("permissions-" + identity + ".p7s")).string();
  files.check(field);
  return files;
}

std::string cyclone_security_config(const SecurityFiles& security) {
  const std::string dir = cyclone_plugin_dir();
  auto library = [&](const std::string& name, const std::string& init,
                     const std::string& finalize) {
    const std::string path = dir.empty() ? name : dir + "/lib" + name + ".so";
    return "<Library path=\"" + xml_escape(path) + "\" initFunction=\"" + init +
           "\" finalizeFunction=\"" + finalize + "\"/>";
  };
  auto uri = [](const std::string& path) { return xml_escape(file_uri(path)); };
  return "<CycloneDDS><Domain id=\"any\"><Security>"
         "<Authentication>" +
         library("dds_security_auth", "init_authentication", "finalize_authentication") +
         "<IdentityCA>" + uri(security.identity_ca) + "</IdentityCA>" + "<IdentityCertificate>" +
         uri(security.identity_certificate) + "</IdentityCertificate>" + "<PrivateKey>" +
         uri(security.private_key) + "</PrivateKey>" + "</Authentication>" + "<AccessControl>" +
         library("dds_security_ac", "init_access_control", "finalize_access_control") +
         "<PermissionsCA>" + uri(security.permissions_ca) + "</PermissionsCA>" + "<Governance>" +
         uri(security.governance) + "</Governance>" + "<Permissions>" + uri(security.permissions) +
         "</Permissions>" + "</AccessControl>" + "<Cryptographic>" +
         library("dds_security_crypto", "init_crypto", "finalize_crypto") + "</Cryptographic>" +
         "</Security></Domain></CycloneDDS>";
}

}  // namespace mpcg::dds
