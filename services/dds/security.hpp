#pragma once
// DDS-Security for every radreg participant: the `dds.security` config section, a check of its
// files before Fast DDS reads them, and the participant properties of the builtin plugins
// (DDS:Auth:PKI-DH, DDS:Access:Permissions, DDS:Crypto:AES-GCM-GMAC).
//
// Why check first: Fast DDS refuses a participant whose certificate expired, whose key is not
// the certificate's, whose permissions are signed by another CA or name its subject in another
// order than RFC 2253, with "cannot create a participant" and no reason. The check names the
// file, the field and what is wrong with it.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "radreg/config/yaml_field.hpp"

namespace radreg::dds {

// An inclusive range of DDS domain ids, as governance and permissions documents give them.
struct DomainRange {
  int min = 0;
  int max = 0;
};

struct SecuritySettings {
  std::string identity_ca;     // PEM: the CA that signs identity certificates
  std::string certificate;     // PEM: this participant's identity, signed by identity_ca
  std::string private_key;     // PEM: its private key (unencrypted)
  std::string permissions_ca;  // PEM: the CA that signs governance and permissions
  std::string governance;      // S/MIME signed governance XML (openssl smime -sign -text)
  std::string permissions;     // S/MIME signed permissions XML with a grant for `subject`
  std::string identity_crl;    // optional PEM: certificates identity_ca revoked
  // Found by the check:
  std::string subject;  // the certificate's subject, RFC 2253
  std::string grant;    // the name of the permissions' grant for it
  std::vector<DomainRange> governance_domains;
  std::vector<DomainRange> permission_domains;
  // A domain rule of the governance protects whole RTPS messages (rtps_protection_kind SIGN or
  // ENCRYPT): the participant then paces its writers (participant.cpp says why).
  bool rtps_protected = false;
};

// dds.security: {identity_ca, certificate, private_key, permissions_ca, governance,
// permissions, identity_crl (optional)}, each a file relative to the config file. Every file is
// read and checked (see above); a problem is a ConfigError naming the key, the file and the reason.
SecuritySettings parse_security_settings(const config::YamlField& security);

// Why the governance or the permissions do not cover the domain; nothing when they do.
std::optional<std::string> domain_not_covered(const SecuritySettings& security, int domain);

// The participant properties (name, value) that turn the builtin plugins on with these files.
std::vector<std::pair<std::string, std::string>> security_properties(
    const SecuritySettings& security);

// "0-232" or "0-3, 7-9".
std::string describe(const std::vector<DomainRange>& ranges);

}  // namespace radreg::dds
