// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "dds/security/access_documents.h"

namespace fdisim::dds::security {

/// The files one member needs to take part in an authenticated run (Fast DDS's builtin
/// PKI-DH, Access-Permissions and AES-GCM-GMAC plugins), all in one folder.
struct MemberFiles {
  static constexpr const char* kIdentityCa = "identity_ca.pem";
  static constexpr const char* kCertificate = "certificate.pem";
  static constexpr const char* kPrivateKey = "private_key.pem";
  static constexpr const char* kGovernance = "governance.p7s";
  static constexpr const char* kPermissions = "permissions.p7s";
};

/// Makes a run's credentials under `folder` (created 0700, must not exist): a certificate
/// authority made for this run alone, whose private key never leaves this process, and for
/// each grant a folder `<folder>/<member>` (0700) with the CA's certificate, the member's key
/// (P-256, file 0600) and certificate signed by the CA, and the governance and the member's
/// permissions signed by the CA (S/MIME, as `openssl smime -sign -text` writes them). Valid
/// from an hour ago for `valid_days`. Throws std::runtime_error naming the file or the OpenSSL
/// call that failed.
void write_run_credentials(const std::string& folder, int domain, const std::string& partition,
                           const std::vector<MemberGrant>& grants, int valid_days = 400);

}  // namespace fdisim::dds::security
