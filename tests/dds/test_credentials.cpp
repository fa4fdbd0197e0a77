// SPDX-License-Identifier: MIT
// The credentials a launch makes for its run (dds/security/): what each member may do, files
// that OpenSSL verifies against the run's own authority, and folders only their owner can read.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <filesystem>

#include <openssl/bio.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include "config/scenario.h"
#include "dds/participant.h"
#include "dds/security/credentials.h"
#include "dds/security/run_grants.h"
#include "dds/wiring.h"

using namespace fdisim;
namespace sec = fdisim::dds::security;
using sec::MemberFiles;
using sec::MemberGrant;
using sec::permissions_xml;
using sec::run_grants;
using sec::subject_name;
using sec::write_run_credentials;

namespace {

X509* load_cert(const std::string& path) {
  BIO* bio = BIO_new_file(path.c_str(), "r");
  REQUIRE(bio != nullptr);
  X509* cert = PEM_read_bio_X509(bio, nullptr, nullptr, nullptr);
  BIO_free(bio);
  REQUIRE(cert != nullptr);
  return cert;
}

std::string rfc2253(X509_NAME* name) {
  BIO* bio = BIO_new(BIO_s_mem());
  X509_NAME_print_ex(bio, name, 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio, &data);
  std::string s(data, static_cast<std::size_t>(n));
  BIO_free(bio);
  return s;
}

// Verifies a signed document as Fast DDS does (SMIME_read_PKCS7, PKCS7_verify with PKCS7_TEXT
// against a store holding the CA); returns the content, "" when it does not verify.
std::string verified(const std::string& path, X509* ca) {
  X509_STORE* store = X509_STORE_new();
  X509_STORE_add_cert(store, ca);
  BIO* in = BIO_new_file(path.c_str(), "r");
  BIO* indata = nullptr;
  PKCS7* p7 = SMIME_read_PKCS7(in, &indata);
  BIO* out = BIO_new(BIO_s_mem());
  std::string content;
  if (p7 != nullptr && PKCS7_verify(p7, nullptr, store, indata, out, PKCS7_TEXT) == 1) {
    char* data = nullptr;
    const long n = BIO_get_mem_data(out, &data);
    content.assign(data, static_cast<std::size_t>(n));
  }
  PKCS7_free(p7);
  BIO_free(indata);
  BIO_free(in);
  BIO_free(out);
  X509_STORE_free(store);
  return content;
}

bool verifies(X509* cert, X509* ca) {
  X509_STORE* store = X509_STORE_new();
  X509_STORE_add_cert(store, ca);
  X509_STORE_CTX* ctx = X509_STORE_CTX_new();
  X509_STORE_CTX_init(ctx, store, cert, nullptr);
  const bool ok = X509_verify_cert(ctx) == 1;
  X509_STORE_CTX_free(ctx);
  X509_STORE_free(store);
  return ok;
}

int mode_of(const std::string& path) {
  struct stat st {};
  REQUIRE(::stat(path.c_str(), &st) == 0);
  return static_cast<int>(st.st_mode & 0777);
}

const MemberGrant& grant_of(const std::vector<MemberGrant>& grants, const std::string& member) {
  const auto it = std::find_if(grants.begin(), grants.end(),
                               [&](const MemberGrant& g) { return g.member == member; });
  REQUIRE(it != grants.end());
  return *it;
}

bool has(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

SCENARIO("each member of a run may publish its own topics and read its inputs, nothing else") {
  const config::Scenario s = config::load_scenario(std::string(FDISIM_SOURCE_DIR) +
                                                   "/deploy/scenarios/swap-smac-emmae.yaml");
  const std::vector<MemberGrant> grants = run_grants(fdisim::dds::wiring_of(s));
  const MemberGrant& sensors = grant_of(grants, "sensors");
  CHECK(has(sensors.publish, fdisim::dds::wire_topic("sensor_readings")));
  CHECK(has(sensors.publish, fdisim::dds::kReportTopic));
  CHECK_FALSE(has(sensors.publish, fdisim::dds::wire_topic("aircraft_state")));
  CHECK_FALSE(has(sensors.publish, fdisim::dds::kGrantTopic));
  CHECK(has(sensors.subscribe, fdisim::dds::wire_topic("aircraft_state")));
  CHECK(has(sensors.subscribe, fdisim::dds::kGrantTopic));
  const MemberGrant& plant = grant_of(grants, "plant");
  CHECK(has(plant.publish, fdisim::dds::wire_topic("aircraft_state")));
  CHECK_FALSE(has(plant.publish, fdisim::dds::wire_topic("sensor_readings")));
  const MemberGrant& coordinator = grant_of(grants, sec::kCoordinatorIdentity);
  CHECK(coordinator.publish == std::vector<std::string>{fdisim::dds::kGrantTopic,
                                                        fdisim::dds::kScenarioTopic,
                                                        fdisim::dds::kCtlAckTopic});

  const MemberGrant& ctl = grant_of(grants, sec::kCtlIdentity);
  CHECK(ctl.publish == std::vector<std::string>{fdisim::dds::kCtlCommandTopic});
  // No topic has two publishers among the grants.
  std::vector<std::string> published;
  for (const auto& g : grants) {
    for (const auto& t : g.publish) {
      if (t != fdisim::dds::kReportTopic) published.push_back(t);
    }
  }
  std::sort(published.begin(), published.end());
  CHECK(std::adjacent_find(published.begin(), published.end()) == published.end());
}

SCENARIO("a run's credentials verify against its own authority and stay private") {
  const std::string folder = (std::filesystem::temp_directory_path() /
                              ("fdisim-credentials-test-" + std::to_string(::getpid())))
                                 .string();
  std::filesystem::remove_all(folder);
  const std::vector<MemberGrant> grants{{"plant", {"aircraft_state"}, {"actuator_commands"}},
                                        {"sensors", {"sensor_readings"}, {"aircraft_state"}}};
  write_run_credentials(folder, 7, "fdisim-7", grants);
  CHECK(mode_of(folder) == 0700);
  for (const auto& g : grants) {
    const std::string dir = folder + "/" + g.member;
    INFO(dir);
    CHECK(mode_of(dir) == 0700);
    CHECK(mode_of(dir + "/" + MemberFiles::kPrivateKey) == 0600);
    X509* ca = load_cert(dir + "/" + MemberFiles::kIdentityCa);
    X509* cert = load_cert(dir + "/" + MemberFiles::kCertificate);
    CHECK(verifies(cert, ca));
    CHECK(rfc2253(X509_get_subject_name(cert)) == subject_name(g.member));
    const std::string permissions = verified(dir + "/" + MemberFiles::kPermissions, ca);
    CHECK(permissions.find("<subject_name>" + subject_name(g.member) + "</subject_name>") !=
          std::string::npos);
    CHECK(permissions.find("<topic>" + g.publish.front() + "</topic>") != std::string::npos);
    CHECK(permissions.find("<partition>fdisim-7</partition>") != std::string::npos);
    CHECK(verified(dir + "/" + MemberFiles::kGovernance, ca).find("<id>7</id>") !=
          std::string::npos);
    X509_free(cert);
    X509_free(ca);
  }
  // Another run's authority verifies none of them: each run trusts only itself.
  const std::string other = folder + "-other";
  std::filesystem::remove_all(other);
  write_run_credentials(other, 7, "fdisim-7", grants);
  X509* other_ca = load_cert(other + "/plant/" + MemberFiles::kIdentityCa);
  X509* cert = load_cert(folder + "/plant/" + MemberFiles::kCertificate);
  CHECK_FALSE(verifies(cert, other_ca));
  CHECK(verified(folder + "/plant/" + MemberFiles::kPermissions, other_ca).empty());
  X509_free(cert);
  X509_free(other_ca);
  // An existing folder is refused, never reused.
  CHECK_THROWS_WITH(write_run_credentials(folder, 7, "fdisim-7", grants),
                    Catch::Contains("cannot create " + folder));
  std::filesystem::remove_all(folder);
  std::filesystem::remove_all(other);
}

SCENARIO("names that would widen a grant are refused") {
  CHECK_THROWS(permissions_xml({"plant", {"aircraft_*"}, {}}, 1, "fdisim-1", "a", "b"));
  CHECK_THROWS(permissions_xml({"pl<ant", {"x"}, {}}, 1, "fdisim-1", "a", "b"));
  CHECK_THROWS(subject_name("a,O=other"));
}
