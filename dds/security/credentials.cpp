// SPDX-License-Identifier: MIT
#include "dds/security/credentials.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <memory>
#include <stdexcept>

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/rand.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

namespace fdisim::dds::security {
namespace {

struct Free {
  void operator()(EVP_PKEY* p) const { EVP_PKEY_free(p); }
  void operator()(X509* p) const { X509_free(p); }
  void operator()(BIO* p) const { BIO_free(p); }
  void operator()(PKCS7* p) const { PKCS7_free(p); }
};
template <class T>
using Owned = std::unique_ptr<T, Free>;

[[noreturn]] void fail(const std::string& what) {
  const unsigned long code = ERR_get_error();
  char reason[256] = "";
  if (code != 0) ERR_error_string_n(code, reason, sizeof reason);
  throw std::runtime_error("run credentials: " + what + (code ? std::string(": ") + reason : ""));
}

template <class T>
T* check(T* p, const char* call) {
  if (p == nullptr) fail(call);
  return p;
}
void check(int ok, const char* call) {
  if (ok != 1) fail(call);
}

std::string bio_text(BIO* bio) {
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio, &data);
  return std::string(data, static_cast<std::size_t>(n));
}

void write_file(const std::string& path, const std::string& text, mode_t mode) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
  if (fd < 0) throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = errno;
      ::close(fd);
      throw std::runtime_error("cannot write " + path + ": " + std::strerror(e));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0)
    throw std::runtime_error("cannot close " + path + ": " + std::strerror(errno));
}

void make_private_dir(const std::string& path) {
  if (::mkdir(path.c_str(), 0700) != 0) {
    throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
  }
}

Owned<EVP_PKEY> new_key() {
  return Owned<EVP_PKEY>(check(EVP_EC_gen("P-256"), "EVP_EC_gen(P-256)"));
}

void add_extension(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  X509_EXTENSION* ext =
      check(X509V3_EXT_conf_nid(nullptr, &ctx, nid, value), "X509V3_EXT_conf_nid");
  const int ok = X509_add_ext(cert, ext, -1);
  X509_EXTENSION_free(ext);
  check(ok, "X509_add_ext");
}

// `issuer` null: self-signed (the CA).
Owned<X509> new_certificate(const std::string& common_name, EVP_PKEY* key, X509* issuer,
                            EVP_PKEY* issuer_key, int valid_days) {
  Owned<X509> cert(check(X509_new(), "X509_new"));
  check(X509_set_version(cert.get(), 2), "X509_set_version");
  unsigned char serial[16];
  check(RAND_bytes(serial, sizeof serial), "RAND_bytes");
  serial[0] &= 0x7f;  // a positive serial
  BIGNUM* bn = check(BN_bin2bn(serial, sizeof serial, nullptr), "BN_bin2bn");
  const bool serial_ok = BN_to_ASN1_INTEGER(bn, X509_get_serialNumber(cert.get())) != nullptr;
  BN_free(bn);
  if (!serial_ok) fail("BN_to_ASN1_INTEGER");
  check(X509_gmtime_adj(X509_getm_notBefore(cert.get()), -3600) != nullptr ? 1 : 0,
        "X509_gmtime_adj");
  check(X509_gmtime_adj(X509_getm_notAfter(cert.get()), 86400L * valid_days) != nullptr ? 1 : 0,
        "X509_gmtime_adj");
  X509_NAME* name = X509_get_subject_name(cert.get());
  // Subject "CN=<name>,O=fdisim" in RFC 2253 order: O first in the DER sequence.
  check(X509_NAME_add_entry_by_txt(name, "O", MBSTRING_UTF8,
                                   reinterpret_cast<const unsigned char*>("fdisim"), -1, -1, 0),
        "X509_NAME_add_entry_by_txt(O)");
  check(X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_UTF8,
                                   reinterpret_cast<const unsigned char*>(common_name.c_str()), -1,
                                   -1, 0),
        "X509_NAME_add_entry_by_txt(CN)");
  X509* signer = issuer != nullptr ? issuer : cert.get();
  check(X509_set_issuer_name(cert.get(), X509_get_subject_name(signer)), "X509_set_issuer_name");
  check(X509_set_pubkey(cert.get(), key), "X509_set_pubkey");
  if (issuer == nullptr) {
    add_extension(cert.get(), signer, NID_basic_constraints, "critical,CA:TRUE");
    add_extension(cert.get(), signer, NID_key_usage,
                  "critical,keyCertSign,cRLSign,digitalSignature");
  } else {
    add_extension(cert.get(), signer, NID_basic_constraints, "critical,CA:FALSE");
    add_extension(cert.get(), signer, NID_key_usage, "critical,digitalSignature,keyAgreement");
  }
  add_extension(cert.get(), signer, NID_subject_key_identifier, "hash");
  if (X509_sign(cert.get(), issuer_key != nullptr ? issuer_key : key, EVP_sha256()) <= 0) {
    fail("X509_sign");
  }
  return cert;
}

std::string pem(X509* cert) {
  Owned<BIO> bio(check(BIO_new(BIO_s_mem()), "BIO_new"));
  check(PEM_write_bio_X509(bio.get(), cert), "PEM_write_bio_X509");
  return bio_text(bio.get());
}

std::string pem(EVP_PKEY* key) {
  Owned<BIO> bio(check(BIO_new(BIO_s_mem()), "BIO_new"));
  check(PEM_write_bio_PrivateKey(bio.get(), key, nullptr, nullptr, 0, nullptr, nullptr),
        "PEM_write_bio_PrivateKey");
  return bio_text(bio.get());
}

// What `openssl smime -sign -text -signer CA -inkey KEY` writes: a detached, clear-signed
// S/MIME message, which Fast DDS reads back with SMIME_read_PKCS7 + PKCS7_verify(PKCS7_TEXT).
std::string smime_signed(const std::string& document, X509* ca, EVP_PKEY* ca_key) {
  const int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  Owned<BIO> in(check(BIO_new_mem_buf(document.data(), static_cast<int>(document.size())),
                      "BIO_new_mem_buf"));
  Owned<PKCS7> p7(check(PKCS7_sign(ca, ca_key, nullptr, in.get(), flags), "PKCS7_sign"));
  Owned<BIO> again(check(BIO_new_mem_buf(document.data(), static_cast<int>(document.size())),
                         "BIO_new_mem_buf"));
  Owned<BIO> out(check(BIO_new(BIO_s_mem()), "BIO_new"));
  check(SMIME_write_PKCS7(out.get(), p7.get(), again.get(), flags), "SMIME_write_PKCS7");
  return bio_text(out.get());
}

std::string utc(std::time_t t) {
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

}  // namespace

void write_run_credentials(const std::string& folder, int domain, const std::string& partition,
                           const std::vector<MemberGrant>& grants, int valid_days) {
  make_private_dir(folder);
  const Owned<EVP_PKEY> ca_key = new_key();
  const Owned<X509> ca = new_certificate("fdisim run authority " + std::to_string(::getpid()),
                                         ca_key.get(), nullptr, nullptr, valid_days);
  const std::string ca_pem = pem(ca.get());
  const std::string governance = smime_signed(governance_xml(domain), ca.get(), ca_key.get());
  const std::time_t now = std::time(nullptr);
  const std::string not_before = utc(now - 3600);
  const std::string not_after = utc(now + 86400L * valid_days);
  for (const MemberGrant& g : grants) {
    const std::string dir = folder + "/" + g.member;
    make_private_dir(dir);
    const Owned<EVP_PKEY> key = new_key();
    const Owned<X509> cert =
        new_certificate(g.member, key.get(), ca.get(), ca_key.get(), valid_days);
    const std::string permissions = smime_signed(
        permissions_xml(g, domain, partition, not_before, not_after), ca.get(), ca_key.get());
    write_file(dir + "/" + MemberFiles::kIdentityCa, ca_pem, 0600);
    write_file(dir + "/" + MemberFiles::kCertificate, pem(cert.get()), 0600);
    write_file(dir + "/" + MemberFiles::kPrivateKey, pem(key.get()), 0600);
    write_file(dir + "/" + MemberFiles::kGovernance, governance, 0600);
    write_file(dir + "/" + MemberFiles::kPermissions, permissions, 0600);
  }
}

}  // namespace fdisim::dds::security
