#include "runtime/security.h"

#include <openssl/bio.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

namespace roadrig::security {

namespace {

namespace fs = std::filesystem;

struct FileCloser {
  void operator()(BIO* b) const { BIO_free(b); }
  void operator()(X509* x) const { X509_free(x); }
  void operator()(EVP_PKEY* k) const { EVP_PKEY_free(k); }
  void operator()(PKCS7* p) const { PKCS7_free(p); }
  void operator()(X509_STORE* s) const { X509_STORE_free(s); }
};
template <class T>
using Owned = std::unique_ptr<T, FileCloser>;

Owned<X509> ReadCertificate(const std::string& path) {
  Owned<BIO> in(BIO_new_file(path.c_str(), "r"));
  if (!in) return nullptr;
  return Owned<X509>(PEM_read_bio_X509(in.get(), nullptr, nullptr, nullptr));
}

// "Dec 20 21:52:22 2027 GMT" of an ASN.1 time.
std::string TimeText(const ASN1_TIME* t) {
  Owned<BIO> out(BIO_new(BIO_s_mem()));
  ASN1_TIME_print(out.get(), t);
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

// The content of a signed document (S/MIME, clear text) when `ca` signed it; "" with `why`.
std::string VerifiedContent(const std::string& path, X509* ca, std::string* why) {
  Owned<BIO> in(BIO_new_file(path.c_str(), "r"));
  if (!in) {
    *why = "cannot be read";
    return "";
  }
  BIO* content = nullptr;
  Owned<PKCS7> p7(SMIME_read_PKCS7(in.get(), &content));
  Owned<BIO> content_owned(content);
  if (!p7) {
    *why = "is not a signed document (S/MIME): roadrig security init writes it";
    return "";
  }
  Owned<X509_STORE> store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  Owned<BIO> out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1) {
    *why =
        "its signature does not verify against the folder's authority (ca.pem): it was changed "
        "after it was signed, or another authority signed it";
    return "";
  }
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

Grant GrantOf(const std::string& role) {
  // Every process announces its control (ready, start, end) and its status, and reads both.
  if (role == "plant") {
    return {{"state", "progress", "control", "metrics", "plant_report", "status"},
            {"road", "driver", "control", "status"}};
  }
  if (role == "road") return {{"road", "control", "status"}, {"progress", "control", "status"}};
  if (role == "driver") {
    return {{"driver", "control", "status"}, {"state", "progress", "control", "status"}};
  }
  if (role == "monitor") {
    return {
        {"control", "status"},
        {"road", "driver", "state", "progress", "control", "metrics", "plant_report", "status"}};
  }
  if (role == "doctor") return {{"doctor"}, {"doctor", "control", "status"}};
  return {};
}

std::string SubjectOf(const std::string& identity) {
  return "CN=roadrig " + identity + ",O=roadrig lab";
}

std::string Check(const std::string& dir, const std::string& identity, const std::string& role,
                  Identity* resolved) {
  std::error_code ec;
  const fs::path root = fs::absolute(dir, ec);
  if (!fs::is_directory(root, ec)) {
    return dir + ": no such folder (roadrig security init " + dir + " makes one)";
  }
  const fs::path own = root / identity;
  if (!fs::is_directory(own, ec)) {
    return (own).string() + ": no identity '" + identity +
           "' in this folder (roadrig security init makes plant, road, driver, monitor and "
           "doctor; roadrig security add-driver NAME another driver)";
  }
  for (const fs::path& f : {root / "ca.pem", root / "governance.p7s", own / "role",
                            own / "cert.pem", own / "key.pem", own / "permissions.p7s"}) {
    if (!fs::is_regular_file(f, ec)) return f.string() + ": missing";
  }
  std::string their_role = Slurp((own / "role").string());
  while (!their_role.empty() && (their_role.back() == '\n' || their_role.back() == ' ')) {
    their_role.pop_back();
  }
  if (their_role != role) {
    return (own / "role").string() + ": identity '" + identity + "' is a " + their_role +
           ", not a " + role + " (--identity names the identity of this process)";
  }
  struct stat st {};
  const std::string key_path = (own / "key.pem").string();
  if (::stat(key_path.c_str(), &st) != 0 || (st.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    return key_path + ": readable by others (mode " + mode + "): chmod 600 " + key_path;
  }
  const Owned<X509> ca = ReadCertificate((root / "ca.pem").string());
  if (!ca) return (root / "ca.pem").string() + ": not a PEM certificate";
  const std::string cert_path = (own / "cert.pem").string();
  const Owned<X509> cert = ReadCertificate(cert_path);
  if (!cert) return cert_path + ": not a PEM certificate";
  if (X509_verify(cert.get(), X509_get0_pubkey(ca.get())) != 1) {
    return cert_path + ": not issued by this folder's authority (" + (root / "ca.pem").string() +
           ")";
  }
  if (X509_cmp_current_time(X509_get0_notBefore(cert.get())) > 0) {
    return cert_path + ": not valid before " + TimeText(X509_get0_notBefore(cert.get()));
  }
  if (X509_cmp_current_time(X509_get0_notAfter(cert.get())) < 0) {
    return cert_path + ": expired on " + TimeText(X509_get0_notAfter(cert.get())) +
           " (roadrig security renew " + dir + " " + identity + " issues a new one)";
  }
  if (X509_cmp_current_time(X509_get0_notAfter(ca.get())) < 0) {
    return (root / "ca.pem").string() + ": the authority expired on " +
           TimeText(X509_get0_notAfter(ca.get())) + " (make a new folder: roadrig security init)";
  }
  {
    Owned<BIO> in(BIO_new_file(key_path.c_str(), "r"));
    Owned<EVP_PKEY> key(in ? PEM_read_bio_PrivateKey(in.get(), nullptr, nullptr, nullptr)
                           : nullptr);
    if (!key) return key_path + ": not a PEM private key";
    if (X509_check_private_key(cert.get(), key.get()) != 1) {
      return key_path + ": not the key of " + cert_path;
    }
  }
  std::string why;
  const std::string governance_path = (root / "governance.p7s").string();
  if (VerifiedContent(governance_path, ca.get(), &why).empty()) return governance_path + ": " + why;
  const std::string permissions_path = (own / "permissions.p7s").string();
  const std::string permissions = VerifiedContent(permissions_path, ca.get(), &why);
  if (permissions.empty()) return permissions_path + ": " + why;
  char subject[256] = {};
  {
    Owned<BIO> out(BIO_new(BIO_s_mem()));
    X509_NAME_print_ex(out.get(), X509_get_subject_name(cert.get()), 0, XN_FLAG_RFC2253);
    char* data = nullptr;
    const long n = BIO_get_mem_data(out.get(), &data);
    std::snprintf(subject, sizeof subject, "%.*s", static_cast<int>(n), data);
  }
  if (permissions.find(std::string("<subject_name>") + subject + "</subject_name>") ==
      std::string::npos) {
    return permissions_path + ": grants nothing to this certificate's subject (" + subject + ")";
  }
  resolved->dir = root.string();
  resolved->name = identity;
  resolved->role = role;
  return "";
}

std::vector<std::pair<std::string, std::string>> ParticipantProperties(const Identity& identity) {
  const std::string root = "file://" + identity.dir + "/";  // file:///abs/path
  const std::string own = root + identity.name + "/";
  return {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", root + "ca.pem"},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", own + "cert.pem"},
      {"dds.sec.auth.builtin.PKI-DH.private_key", own + "key.pem"},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", root + "ca.pem"},
      {"dds.sec.access.builtin.Access-Permissions.governance", root + "governance.p7s"},
      {"dds.sec.access.builtin.Access-Permissions.permissions", own + "permissions.p7s"},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
}

}  // namespace roadrig::security
