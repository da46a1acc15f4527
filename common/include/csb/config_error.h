// What is wrong with a config file, in the one wording every process uses: "FILE: KEY: REASON", or "FILE: REASON"
// when the file as a whole is wrong (cannot be read, not YAML). KEY is dotted ("balance.kr").
#pragma once

#include <stdexcept>
#include <string>

namespace csb {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, const std::string& key, const std::string& reason)
      : std::runtime_error(Wording(file, key, reason)), file_(file), key_(key), reason_(reason) {}

  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }  // empty when the file as a whole is wrong
  const std::string& reason() const { return reason_; }

 private:
  static std::string Wording(const std::string& file, const std::string& key, const std::string& reason) {
    return key.empty() ? file + ": " + reason : file + ": " + key + ": " + reason;
  }

  std::string file_, key_, reason_;
};

}  // namespace csb
