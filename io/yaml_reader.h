// Strict reading of YAML mappings over yaml-cpp: unknown and duplicate keys,
// wrong types and impossible values are InputErrors naming file, line, column
// and the dotted key path.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "base/input_error.h"

namespace twbmr {

// Parses a whole file; syntax errors and unreadable files become InputErrors.
YAML::Node LoadYamlFile(const std::string& path);

// "file:line:col" of a node (yaml-cpp marks are 0-based).
std::string Where(const std::string& file, const YAML::Node& node);

class MapReader {
 public:
  // node must be a mapping; path is its dotted key path ("" for the root).
  MapReader(const YAML::Node& node, std::string path, std::string file);

  bool Has(const std::string& key) const;

  // Each Read leaves *out unchanged when the key is absent and returns
  // whether it was present.
  bool Read(const std::string& key, double* out);
  bool Read(const std::string& key, int* out);
  // The whole range 0 .. 2^64 - 1, exactly (seeds).
  bool Read(const std::string& key, std::uint64_t* out);
  bool Read(const std::string& key, bool* out);
  bool Read(const std::string& key, std::string* out);
  // null or absent leaves it empty.
  bool Read(const std::string& key, std::optional<double>* out);

  // A nested mapping; marks the key as used.
  MapReader Map(const std::string& key);
  // A nested node of any kind; marks the key as used.
  YAML::Node Node(const std::string& key);

  // Throws if any key was never read: it is unknown here. The message
  // lists the keys this place asked for (those of this mapping's kind, as
  // the reader read it) with the nearest as "did you mean".
  void Finish() const;

  [[noreturn]] void Fail(const std::string& key, const std::string& problem) const;
  // "file:line:col: key.path" of the key's value (of the mapping when absent):
  // how a later check, e.g. by NLopt, names the setting it refuses.
  std::string Locate(const std::string& key) const;
  [[noreturn]] void FailMissing(const std::string& key) const;

  std::string KeyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  std::vector<std::string> Keys() const;

 private:
  YAML::Node Scalar(const std::string& key);

  // Every key looked for, present or not, in the order asked.
  void Asked(const std::string& key) const;

  YAML::Node node_;
  std::string path_;
  std::string file_;
  std::set<std::string> used_;
  mutable std::vector<std::string> asked_;
};

// Called with (file, place, key) for every key any reader looks for,
// present or not; the place is the key path with list indices dropped
// ("scenarios[].reference"). The job reference's test watches with it that
// the documented keys are the keys read. Not for concurrent readers.
using KeyObserver = void (*)(const std::string& file, const std::string& place, const std::string& key);
void SetKeyObserver(KeyObserver observer);

// A whole number 0 .. 2^64 - 1 written in decimal digits, exactly (seeds
// in files and on the command line); false for anything else.
bool ParseUint64(const std::string& text, std::uint64_t* out);

// A --seed option's text as a seed; an InputError naming --seed otherwise.
std::uint64_t ParseSeedOption(const std::string& text);

// A non-empty list of names at key.
std::vector<std::string> ReadNameList(MapReader& r, const std::string& key);

// A list of exactly `count` finite numbers at key.
std::vector<double> ReadNumberList(MapReader& r, const std::string& key, std::size_t count);

// Scalar text of a node for messages.
std::string Describe(const YAML::Node& node);

// Requirement checks that throw through the reader.
void RequirePositive(MapReader& r, const std::string& key, double value);
void RequireNonNegative(MapReader& r, const std::string& key, double value);

}  // namespace twbmr
