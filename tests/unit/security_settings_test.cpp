// dds.security: what a good PKI gives, and every fault the check before Fast DDS names (Fast DDS
// itself only says that it cannot create a participant). The PKI is made once by
// deploy/security/make-pki.sh, as an operator would.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "dds/security.hpp"
#include "radreg/config/yaml_field.hpp"

namespace radreg::dds {
namespace {

namespace fs = std::filesystem;

int run(const std::string& command) { return std::system((command + " >/dev/null 2>&1").c_str()); }

class SecuritySettingsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    pki_ = fs::temp_directory_path() / ("radreg-security-test-" + std::to_string(::getpid()));
    fs::remove_all(pki_);
    const std::string script =
        std::string("bash '") + RADREG_SOURCE_DIR + "/deploy/security/make-pki.sh'";
    const std::string out = "'" + pki_.string() + "'";
    ASSERT_EQ(run(script + " --domains 0-99 " + out + " site:A site:B site:R"), 0);
    ASSERT_EQ(run(script + " --not-before 20240101000000Z --not-after 20240201000000Z " + out +
                  " site:old"),
              0);
    ASSERT_EQ(run(script + " --revoke R " + out), 0);
  }
  static void TearDownTestSuite() { fs::remove_all(pki_); }

  static std::string file(const std::string& relative) { return (pki_ / relative).string(); }
  struct Files {
    std::string identity_ca = file("identity_ca.pem");
    std::string certificate = file("A/cert.pem");
    std::string private_key = file("A/key.pem");
    std::string permissions_ca = file("permissions_ca.pem");
    std::string governance = file("governance.p7s");
    std::string permissions = file("A/permissions.p7s");
    std::string identity_crl;
  };
  static SecuritySettings parse(const Files& f) {
    std::string yaml = "{identity_ca: " + f.identity_ca + ", certificate: " + f.certificate +
                       ", private_key: " + f.private_key + ", permissions_ca: " + f.permissions_ca +
                       ", governance: " + f.governance + ", permissions: " + f.permissions;
    if (!f.identity_crl.empty()) yaml += ", identity_crl: " + f.identity_crl;
    return parse_security_settings(config::YamlField::from_string(yaml + "}", "test.yaml"));
  }
  static std::string error_of(const Files& f) {
    try {
      parse(f);
    } catch (const config::ConfigError& e) {
      return e.what();
    }
    return "no error";
  }
  // Signs XML with the permissions CA, as make-pki.sh does.
  static std::string sign(const std::string& xml, const std::string& name) {
    const std::string in = file(name + ".xml");
    const std::string out = file(name + ".p7s");
    std::ofstream(in) << xml;
    EXPECT_EQ(
        run("openssl smime -sign -text -in '" + in + "' -out '" + out + "' -signer '" +
            file("permissions_ca.pem") + "' -inkey '" + file("ca/permissions_ca/key.pem") + "'"),
        0);
    return out;
  }
  static std::string read(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static inline fs::path pki_;
};

TEST_F(SecuritySettingsTest, AGoodIdentityGivesItsSubjectGrantAndDomains) {
  Files f;
  f.identity_crl = file("identity_crl.pem");
  const SecuritySettings s = parse(f);
  EXPECT_EQ(s.subject, "CN=A,OU=site,O=radreg demo");
  EXPECT_EQ(s.grant, "site-A");
  EXPECT_EQ(describe(s.governance_domains), "0-99");
  EXPECT_EQ(describe(s.permission_domains), "0-99");
  EXPECT_FALSE(domain_not_covered(s, 42));
  const auto why = domain_not_covered(s, 150);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("DDS domain 150 is not one of the governance"), std::string::npos) << *why;
  const auto properties = security_properties(s);
  ASSERT_EQ(properties.size(), 10U);
  EXPECT_EQ(properties.front().first, "dds.sec.auth.plugin");
  EXPECT_EQ(properties.back().first, "dds.sec.auth.builtin.PKI-DH.identity_crl");
  EXPECT_EQ(properties.back().second, "file://" + f.identity_crl);
}

// Whole-message protection in the governance paces the participant's writers
// (participant.cpp): it is read from every domain rule.
TEST_F(SecuritySettingsTest, WholeMessageProtectionIsReadFromTheGovernance) {
  const std::string xml = read(file("governance.xml"));
  const auto with = [&](const std::string& kind) {
    std::string text = xml;
    const std::string open = "<rtps_protection_kind>";
    const auto a = text.find(open);
    const auto b = text.find("</rtps_protection_kind>", a);
    EXPECT_NE(a, std::string::npos);
    text.replace(a + open.size(), b - a - open.size(), kind);
    Files f;
    f.governance = sign(text, "governance-" + kind);
    return parse(f).rtps_protected;
  };
  EXPECT_FALSE(with("NONE"));
  EXPECT_TRUE(with("SIGN"));
  EXPECT_TRUE(with("ENCRYPT"));
}

TEST_F(SecuritySettingsTest, AnExpiredCertificateIsNamedWithItsDate) {
  Files f;
  f.certificate = file("old/cert.pem");
  f.private_key = file("old/key.pem");
  const std::string e = error_of(f);
  EXPECT_NE(e.find("test.yaml:1: certificate: certificate"), std::string::npos) << e;
  EXPECT_NE(e.find("of CN=old,OU=site,O=radreg demo expired on 2024-02-01T00:00:00Z"),
            std::string::npos)
      << e;
}

TEST_F(SecuritySettingsTest, ARevokedCertificateIsRefusedWithTheList) {
  Files f;
  f.certificate = file("R/cert.pem");
  f.private_key = file("R/key.pem");
  f.permissions = file("R/permissions.p7s");
  EXPECT_EQ(parse(f).subject, "CN=R,OU=site,O=radreg demo");  // without the list: not known
  f.identity_crl = file("identity_crl.pem");
  const std::string e = error_of(f);
  EXPECT_NE(e.find("is revoked (revocation list"), std::string::npos) << e;
}

TEST_F(SecuritySettingsTest, ACertificateOfAnotherCaIsRefused) {
  Files f;
  f.identity_ca = file("permissions_ca.pem");  // a CA that did not sign A
  const std::string e = error_of(f);
  EXPECT_NE(e.find("is not signed by the identity CA CN=radreg permissions CA"), std::string::npos)
      << e;
  EXPECT_NE(e.find("its issuer is CN=radreg identity CA"), std::string::npos) << e;
}

TEST_F(SecuritySettingsTest, AKeyOfAnotherIdentityIsRefused) {
  Files f;
  f.private_key = file("B/key.pem");
  const std::string e = error_of(f);
  EXPECT_NE(e.find("test.yaml:1: private_key: private key"), std::string::npos) << e;
  EXPECT_NE(e.find("is not the key of certificate"), std::string::npos) << e;
}

TEST_F(SecuritySettingsTest, DocumentsNotSignedByThePermissionsCaAreRefused) {
  Files f;
  f.permissions_ca = file("identity_ca.pem");
  const std::string e = error_of(f);
  EXPECT_NE(e.find("test.yaml:1: governance: file"), std::string::npos) << e;
  EXPECT_NE(e.find("is not signed by the permissions CA"), std::string::npos) << e;
  f = Files{};
  f.governance = file("governance.xml");  // the XML itself, unsigned
  EXPECT_NE(error_of(f).find("is not an S/MIME signed document"), std::string::npos) << error_of(f);
}

TEST_F(SecuritySettingsTest, PermissionsOfAnotherSubjectAreRefusedListingTheirs) {
  Files f;
  f.permissions = file("B/permissions.p7s");
  const std::string e = error_of(f);
  EXPECT_NE(e.find("have no grant for the certificate's subject \"CN=A,OU=site,O=radreg demo\"; "
                   "their grants are for \"CN=B,OU=site,O=radreg demo\""),
            std::string::npos)
      << e;
}

TEST_F(SecuritySettingsTest, ASubjectInAnotherOrderThanRfc2253IsNamed) {
  std::string xml = read(file("A/permissions.xml"));
  const std::string rfc = "CN=A,OU=site,O=radreg demo";
  xml.replace(xml.find(rfc), rfc.size(), "O=radreg demo, OU=site, CN=A");
  Files f;
  f.permissions = sign(xml, "A-reordered");
  const std::string e = error_of(f);
  EXPECT_NE(e.find("in another order than the certificate's RFC 2253 form"), std::string::npos)
      << e;
}

TEST_F(SecuritySettingsTest, AGrantOutsideItsValidityIsRefused) {
  std::string xml = read(file("A/permissions.xml"));
  const auto at = xml.find("<not_after>") + std::string("<not_after>").size();
  xml.replace(at, 19, "2025-01-01T00:00:00");
  Files f;
  f.permissions = sign(xml, "A-lapsed");
  const std::string e = error_of(f);
  EXPECT_NE(e.find("grant site-A for CN=A,OU=site,O=radreg demo is valid from"), std::string::npos)
      << e;
  EXPECT_NE(e.find("to 2025-01-01T00:00:00, not now"), std::string::npos) << e;
}

TEST_F(SecuritySettingsTest, MissingFilesAndKeysAreNamed) {
  Files f;
  f.certificate = file("nobody/cert.pem");
  EXPECT_NE(error_of(f).find("does not exist or is not a regular file"), std::string::npos);
  f = Files{};
  f.identity_ca = "/dev/zero";  // a device: never read for a PEM header
  EXPECT_NE(error_of(f).find("\"/dev/zero\" does not exist or is not a regular file"),
            std::string::npos)
      << error_of(f);
  try {
    parse_security_settings(config::YamlField::from_string("{identity_ca: x}", "test.yaml"));
    ADD_FAILURE() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("certificate"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace radreg::dds
