#pragma once
// SHA-256 (OpenSSL's libcrypto) of bytes fed in pieces, as 64 lowercase hex digits: the checksums
// of the run files (file_seal.hpp, state_checksum.hpp), which Python's hashlib.sha256 recomputes.
#include <cstddef>
#include <memory>
#include <string>

namespace cohdem {

class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void update(const void* data, std::size_t bytes);
  // The digest of everything fed; the object is spent after it.
  std::string hex();

 private:
  struct Context;
  std::unique_ptr<Context> context_;
};

std::string sha256_hex(const std::string& bytes);

}  // namespace cohdem
