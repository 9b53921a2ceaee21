#include "dds/security.hpp"

#include <fmt/format.h>
#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace radreg::dds {
namespace {

using config::YamlField;

// An OpenSSL object owned with its own free function.
template <typename T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
template <typename T, void (*Free)(T*)>
using Owned = std::unique_ptr<T, Deleter<T, Free>>;
using Bio = Owned<BIO, BIO_free_all>;
using Certificate = Owned<X509, X509_free>;
using PrivateKey = Owned<EVP_PKEY, EVP_PKEY_free>;
using Store = Owned<X509_STORE, X509_STORE_free>;
using StoreContext = Owned<X509_STORE_CTX, X509_STORE_CTX_free>;
using Crl = Owned<X509_CRL, X509_CRL_free>;
using Pkcs7 = Owned<PKCS7, PKCS7_free>;

// The reason OpenSSL gave last, without its error-queue codes.
std::string openssl_reason() {
  const unsigned long code = ERR_get_error();
  ERR_clear_error();
  if (code == 0) return "no reason given";
  const char* reason = ERR_reason_error_string(code);
  return reason != nullptr ? reason : fmt::format("OpenSSL error {:#x}", code);
}

std::string from_bio(BIO* bio) {
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio, &data);
  return n > 0 ? std::string(data, static_cast<std::size_t>(n)) : std::string();
}

std::string rfc2253(const X509_NAME* name) {
  const Bio mem(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(mem.get(), name, 0, XN_FLAG_RFC2253);
  return from_bio(mem.get());
}

std::string utc(const ASN1_TIME* t) {
  std::tm tm{};
  if (ASN1_TIME_to_tm(t, &tm) != 1) return "an unreadable time";
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}Z", tm.tm_year + 1900, tm.tm_mon + 1,
                     tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec);
}

Bio open_file(const YamlField& field, const std::string& path) {
  // Not a FIFO or a device: reading one for a PEM header could wait or read forever.
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    field.fail(fmt::format("file \"{}\" does not exist or is not a regular file", path));
  }
  Bio bio(BIO_new_file(path.c_str(), "r"));
  if (!bio) {
    ERR_clear_error();
    field.fail(fmt::format("file \"{}\" cannot be read", path));
  }
  return bio;
}

Certificate read_certificate(const YamlField& field, const std::string& path) {
  const Bio bio = open_file(field, path);
  Certificate cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) {
    field.fail(
        fmt::format("file \"{}\" is not a PEM X.509 certificate ({})", path, openssl_reason()));
  }
  return cert;
}

Store store_of(X509* ca) {
  Store store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  return store;
}

// The revocation list, signed by the identity CA and current, into the store.
void add_crl(const YamlField& field, const std::string& path, X509* ca, X509_STORE* store) {
  const Bio bio = open_file(field, path);
  const Crl crl(PEM_read_bio_X509_CRL(bio.get(), nullptr, nullptr, nullptr));
  if (!crl) {
    field.fail(fmt::format("file \"{}\" is not a PEM certificate revocation list ({})", path,
                           openssl_reason()));
  }
  EVP_PKEY* ca_key = X509_get0_pubkey(ca);
  if (ca_key == nullptr || X509_CRL_verify(crl.get(), ca_key) != 1) {
    ERR_clear_error();
    field.fail(fmt::format("revocation list \"{}\" is not signed by the identity CA", path));
  }
  const ASN1_TIME* next = X509_CRL_get0_nextUpdate(crl.get());
  if (next != nullptr && X509_cmp_current_time(next) < 0) {
    field.fail(fmt::format(
        "revocation list \"{}\" expired on {}: issue a new one (make-pki.sh --revoke or --crl)",
        path, utc(next)));
  }
  X509_STORE_add_crl(store, crl.get());
  X509_STORE_set_flags(store, X509_V_FLAG_CRL_CHECK);
}

// The identity: signed by the identity CA, valid now, not revoked, and the key is its key.
void check_identity(const YamlField& ca_field, const YamlField& cert_field,
                    const YamlField& key_field, const std::optional<YamlField>& crl_field,
                    SecuritySettings& s) {
  const Certificate ca = read_certificate(ca_field, s.identity_ca);
  const Certificate cert = read_certificate(cert_field, s.certificate);
  s.subject = rfc2253(X509_get_subject_name(cert.get()));
  const auto store = store_of(ca.get());
  if (crl_field) add_crl(*crl_field, s.identity_crl, ca.get(), store.get());
  const StoreContext ctx(X509_STORE_CTX_new());
  X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr);
  if (X509_verify_cert(ctx.get()) != 1) {
    const int error = X509_STORE_CTX_get_error(ctx.get());
    std::string why;
    switch (error) {
      case X509_V_ERR_CERT_HAS_EXPIRED:
        why = "expired on " + utc(X509_get0_notAfter(cert.get()));
        break;
      case X509_V_ERR_CERT_REVOKED:
        why = fmt::format("is revoked (revocation list \"{}\")", s.identity_crl);
        break;
      case X509_V_ERR_CERT_NOT_YET_VALID:
        why = "is not valid before " + utc(X509_get0_notBefore(cert.get()));
        break;
      case X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT_LOCALLY:
      case X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT:
      case X509_V_ERR_CERT_SIGNATURE_FAILURE:
      case X509_V_ERR_DEPTH_ZERO_SELF_SIGNED_CERT: {
        const std::string ca_name = rfc2253(X509_get_subject_name(ca.get()));
        const std::string issuer = rfc2253(X509_get_issuer_name(cert.get()));
        why = fmt::format(
            "is not signed by the identity CA {} ({}); its issuer is {}", ca_name, s.identity_ca,
            issuer == ca_name ? issuer + ", a CA of the same name with another key" : issuer);
      } break;
      default:
        why = fmt::format("is refused by the identity CA {}: {}", s.identity_ca,
                          X509_verify_cert_error_string(error));
    }
    ERR_clear_error();
    cert_field.fail(fmt::format("certificate \"{}\" of {} {}", s.certificate, s.subject, why));
  }
  const Bio bio = open_file(key_field, s.private_key);
  const PrivateKey key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
  if (!key) {
    key_field.fail(fmt::format(
        "file \"{}\" is not an unencrypted PEM private key ({}); Fast DDS reads no password here",
        s.private_key, openssl_reason()));
  }
  if (X509_check_private_key(cert.get(), key.get()) != 1) {
    ERR_clear_error();
    key_field.fail(fmt::format("private key \"{}\" is not the key of certificate \"{}\" ({})",
                               s.private_key, s.certificate, s.subject));
  }
}

// The XML an S/MIME document carries, once its signature by the permissions CA is verified.
std::string signed_content(const YamlField& field, const std::string& path, X509_STORE* store,
                           const std::string& ca_path) {
  const Bio bio = open_file(field, path);
  BIO* content_raw = nullptr;
  const Pkcs7 p7(SMIME_read_PKCS7(bio.get(), &content_raw));
  const Bio content(content_raw);
  if (!p7) {
    field.fail(
        fmt::format("file \"{}\" is not an S/MIME signed document ({}); sign the XML with "
                    "openssl smime -sign -text (deploy/security/make-pki.sh)",
                    path, openssl_reason()));
  }
  const Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store, content.get(), out.get(), PKCS7_TEXT) != 1) {
    field.fail(fmt::format("file \"{}\" is not signed by the permissions CA \"{}\" ({})", path,
                           ca_path, openssl_reason()));
  }
  return from_bio(out.get());
}

tinyxml2::XMLElement* child(tinyxml2::XMLElement* e, const char* name) {
  return e != nullptr ? e->FirstChildElement(name) : nullptr;
}

std::string text_of(tinyxml2::XMLElement* e) {
  const char* t = e != nullptr ? e->GetText() : nullptr;
  std::string s = t != nullptr ? t : "";
  const auto first = s.find_first_not_of(" \t\r\n");
  const auto last = s.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
}

// <domains> with <id> and <id_range><min/><max/></id_range> children.
std::vector<DomainRange> domains_of(tinyxml2::XMLElement* domains) {
  std::vector<DomainRange> out;
  for (auto* e = child(domains, nullptr); e != nullptr; e = e->NextSiblingElement()) {
    const std::string name = e->Name();
    if (name == "id") {
      const int id = std::atoi(text_of(e).c_str());
      out.push_back({id, id});
    } else if (name == "id_range") {
      auto* lo = child(e, "min");
      auto* hi = child(e, "max");
      out.push_back({lo != nullptr ? std::atoi(text_of(lo).c_str()) : 0,
                     hi != nullptr ? std::atoi(text_of(hi).c_str()) : 232});
    }
  }
  return out;
}

tinyxml2::XMLElement* parse_dds(const YamlField& field, const std::string& path,
                                const std::string& xml, tinyxml2::XMLDocument& doc) {
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    field.fail(fmt::format("file \"{}\" holds no well-formed XML: {}", path, doc.ErrorStr()));
  }
  auto* root = doc.FirstChildElement("dds");
  if (root == nullptr) field.fail(fmt::format("file \"{}\": no <dds> root element", path));
  return root;
}

// Seconds since the epoch of an XML dateTime (UTC unless it says otherwise; offsets ignored).
std::optional<std::time_t> date_time(const std::string& text) {
  std::tm tm{};
  if (std::sscanf(text.c_str(), "%d-%d-%dT%d:%d:%d", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                  &tm.tm_hour, &tm.tm_min, &tm.tm_sec) != 6) {
    return std::nullopt;
  }
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  return timegm(&tm);
}

// The attributes of an RFC 2253 name, spaces around them dropped ("CN=a, O=b" -> [CN=a, O=b]).
std::vector<std::string> attributes(const std::string& name) {
  std::vector<std::string> out;
  std::string current;
  for (std::size_t i = 0; i <= name.size(); ++i) {
    if (i == name.size() || (name[i] == ',' && (i == 0 || name[i - 1] != '\\'))) {
      const auto a = current.find_first_not_of(' ');
      const auto b = current.find_last_not_of(' ');
      out.push_back(a == std::string::npos ? std::string() : current.substr(a, b - a + 1));
      current.clear();
    } else {
      current += name[i];
    }
  }
  return out;
}

void check_governance(const YamlField& field, const std::string& xml, SecuritySettings& s) {
  tinyxml2::XMLDocument doc;
  auto* root = parse_dds(field, s.governance, xml, doc);
  auto* rules = child(root, "domain_access_rules");
  for (auto* r = child(rules, "domain_rule"); r != nullptr;
       r = r->NextSiblingElement("domain_rule")) {
    for (const DomainRange& d : domains_of(child(r, "domains"))) s.governance_domains.push_back(d);
    const tinyxml2::XMLElement* rtps = r->FirstChildElement("rtps_protection_kind");
    if (rtps != nullptr && rtps->GetText() != nullptr &&
        std::string_view(rtps->GetText()) != "NONE")
      s.rtps_protected = true;
  }
  if (s.governance_domains.empty()) {
    field.fail(fmt::format("governance \"{}\" has no <domain_rule> with <domains>", s.governance));
  }
}

void check_permissions(const YamlField& field, const std::string& xml, SecuritySettings& s) {
  tinyxml2::XMLDocument doc;
  auto* root = parse_dds(field, s.permissions, xml, doc);
  const std::vector<std::string> mine = attributes(s.subject);
  std::vector<std::string> others;
  for (auto* g = child(child(root, "permissions"), "grant"); g != nullptr;
       g = g->NextSiblingElement("grant")) {
    const std::string subject = text_of(child(g, "subject_name"));
    const std::vector<std::string> theirs = attributes(subject);
    const char* name = g->Attribute("name");
    const std::string grant = name != nullptr ? name : "(unnamed)";
    if (theirs != mine) {
      auto a = theirs;
      auto b = mine;
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      if (a == b) {
        field.fail(fmt::format(
            "permissions \"{}\": grant {} names subject \"{}\" in another order than the "
            "certificate's RFC 2253 form \"{}\"; Fast DDS compares them in order (write it as "
            "openssl x509 -noout -subject -nameopt RFC2253 prints it)",
            s.permissions, grant, subject, s.subject));
      }
      others.push_back(subject);
      continue;
    }
    s.grant = grant;
    auto* validity = child(g, "validity");
    const auto from = date_time(text_of(child(validity, "not_before")));
    const auto to = date_time(text_of(child(validity, "not_after")));
    if (!from || !to) {
      field.fail(
          fmt::format("permissions \"{}\": grant {} has no readable <validity> "
                      "(<not_before>/<not_after> as YYYY-MM-DDTHH:MM:SS)",
                      s.permissions, grant));
    }
    const std::time_t now = std::time(nullptr);
    if (now < *from || now > *to) {
      field.fail(fmt::format("permissions \"{}\": grant {} for {} is valid from {} to {}, not now",
                             s.permissions, grant, s.subject,
                             text_of(child(validity, "not_before")),
                             text_of(child(validity, "not_after"))));
    }
    for (auto* r = child(g, "allow_rule"); r != nullptr; r = r->NextSiblingElement("allow_rule")) {
      for (const DomainRange& d : domains_of(child(r, "domains")))
        s.permission_domains.push_back(d);
    }
    return;
  }
  std::string listed;
  for (const auto& o : others) listed += (listed.empty() ? "\"" : ", \"") + o + "\"";
  field.fail(fmt::format(
      "permissions \"{}\" have no grant for the certificate's subject \"{}\"{}", s.permissions,
      s.subject,
      others.empty() ? std::string(" (no grant at all)") : "; their grants are for " + listed));
}

bool covers(const std::vector<DomainRange>& ranges, int domain) {
  return std::any_of(ranges.begin(), ranges.end(),
                     [&](const DomainRange& r) { return r.min <= domain && domain <= r.max; });
}

// Absolute: Fast DDS opens the files long after, from wherever the process then is.
std::string file_uri(const std::string& path) {
  return "file://" + std::filesystem::absolute(path).lexically_normal().string();
}

}  // namespace

SecuritySettings parse_security_settings(const YamlField& security) {
  security.only_keys({"identity_ca", "certificate", "private_key", "permissions_ca", "governance",
                      "permissions", "identity_crl"});
  SecuritySettings s;
  const YamlField identity_ca = security["identity_ca"];
  const YamlField certificate = security["certificate"];
  const YamlField private_key = security["private_key"];
  const YamlField permissions_ca = security["permissions_ca"];
  const YamlField governance = security["governance"];
  const YamlField permissions = security["permissions"];
  s.identity_ca = identity_ca.path_relative_to_file();
  s.certificate = certificate.path_relative_to_file();
  s.private_key = private_key.path_relative_to_file();
  s.permissions_ca = permissions_ca.path_relative_to_file();
  s.governance = governance.path_relative_to_file();
  s.permissions = permissions.path_relative_to_file();
  const std::optional<YamlField> crl = security.optional("identity_crl");
  if (crl) s.identity_crl = crl->path_relative_to_file();
  check_identity(identity_ca, certificate, private_key, crl, s);
  const Certificate ca = read_certificate(permissions_ca, s.permissions_ca);
  const auto store = store_of(ca.get());
  check_governance(governance,
                   signed_content(governance, s.governance, store.get(), s.permissions_ca), s);
  check_permissions(permissions,
                    signed_content(permissions, s.permissions, store.get(), s.permissions_ca), s);
  return s;
}

std::optional<std::string> domain_not_covered(const SecuritySettings& s, int domain) {
  if (!covers(s.governance_domains, domain)) {
    return fmt::format("DDS domain {} is not one of the governance \"{}\" (domains {})", domain,
                       s.governance, describe(s.governance_domains));
  }
  if (!covers(s.permission_domains, domain)) {
    return fmt::format(
        "DDS domain {} is not one the permissions \"{}\" allow {} (grant {}: domains {})", domain,
        s.permissions, s.subject, s.grant, describe(s.permission_domains));
  }
  return std::nullopt;
}

std::vector<std::pair<std::string, std::string>> security_properties(const SecuritySettings& s) {
  std::vector<std::pair<std::string, std::string>> p = {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", file_uri(s.identity_ca)},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", file_uri(s.certificate)},
      {"dds.sec.auth.builtin.PKI-DH.private_key", file_uri(s.private_key)},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", file_uri(s.permissions_ca)},
      {"dds.sec.access.builtin.Access-Permissions.governance", file_uri(s.governance)},
      {"dds.sec.access.builtin.Access-Permissions.permissions", file_uri(s.permissions)},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"}};
  if (!s.identity_crl.empty()) {
    p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_crl", file_uri(s.identity_crl));
  }
  return p;
}

std::string describe(const std::vector<DomainRange>& ranges) {
  std::string out;
  for (const DomainRange& r : ranges) {
    if (!out.empty()) out += ", ";
    out += r.min == r.max ? std::to_string(r.min) : fmt::format("{}-{}", r.min, r.max);
  }
  return out.empty() ? "none" : out;
}

}  // namespace radreg::dds
