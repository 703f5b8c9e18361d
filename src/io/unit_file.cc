#include "rrl/io/unit_file.h"

#include <stdexcept>

#include "rrl/io/sha256.h"

namespace rrl::io {

namespace {

constexpr const char* kChecksumKey = ",\"checksum\":\"";
constexpr std::size_t kHexDigits = 64;

bool is_hex_digest(const std::string& s) {
  if (s.size() != kHexDigits) return false;
  for (char c : s)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

}  // namespace

std::string study_digest(const std::string& program, const nlohmann::json& study) {
  return sha256_hex(std::string(kUnitFormat) + " " + std::to_string(kUnitVersion) + "\n" + program +
                    "\n" + study.dump());
}

std::string unit_file_text(const std::string& id, const std::string& digest,
                           const std::string& result) {
  // The fixed order of the keys is part of the format: the checksum covers these bytes.
  const std::string body = std::string("{\"format\":\"") + kUnitFormat +
                           "\",\"version\":" + std::to_string(kUnitVersion) +
                           ",\"unit\":" + nlohmann::json(id).dump() + ",\"study\":\"" + digest +
                           "\",\"result\":" + nlohmann::json::parse(result).dump();
  return body + kChecksumKey + sha256_hex(body) + "\"}\n";
}

std::string verified_unit_result(const std::string& text, const std::string& path,
                                 const std::string& id, const std::string& digest) {
  auto refuse = [&](const std::string& why) -> std::invalid_argument {
    return std::invalid_argument(path + ": " + why);
  };
  nlohmann::json unit;
  try {
    unit = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    throw refuse(text.empty() ? "empty, not a unit file"
                              : "not JSON (truncated?), not a unit file");
  }
  if (!unit.is_object() || unit.value("format", "") != kUnitFormat) throw refuse("not a unit file");
  if (!unit.contains("version") || unit["version"] != kUnitVersion)
    throw refuse("a unit file of another format version (this rrl reads version " +
                 std::to_string(kUnitVersion) + "; start the study again with --replace)");
  if (!unit.contains("unit") || unit["unit"] != id) throw refuse("not the unit file of unit " + id);
  if (!unit.contains("study") || unit["study"] != digest)
    throw refuse("a unit of another study (other flags, settings, plant, trials or seeds)");
  const std::size_t at = text.rfind(kChecksumKey);
  const std::string tail = "\"}\n";
  const std::size_t start = at + std::string(kChecksumKey).size();
  if (at == std::string::npos || text.size() != start + kHexDigits + tail.size() ||
      text.compare(start + kHexDigits, tail.size(), tail) != 0 ||
      !is_hex_digest(text.substr(start, kHexDigits)))
    throw refuse("no checksum where a unit file has it");
  if (sha256_hex(text.substr(0, at)) != text.substr(start, kHexDigits))
    throw refuse("its checksum does not match its content (changed after it was written)");
  if (!unit.contains("result")) throw refuse("no result");
  return unit["result"].dump();
}

}  // namespace rrl::io
