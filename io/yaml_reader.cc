#include "io/yaml_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "base/spelling.h"

namespace twbmr {

YAML::Node LoadYamlFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  if (s.find('\0') != std::string::npos) throw InputError(path + ":1:1: not a text file (it holds a NUL byte)");
  try {
    YAML::Node root = YAML::Load(s);
    if (!root.IsDefined() || root.IsNull()) throw InputError(path + ":1:1: the file is empty");
    return root;
  } catch (const YAML::ParserException& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": YAML syntax error: " + e.msg);
  }
}

std::string Where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "null";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  return "a mapping";
}

MapReader::MapReader(const YAML::Node& node, std::string path, std::string file)
    : node_(node), path_(std::move(path)), file_(std::move(file)) {
  if (!node_.IsMap()) {
    throw InputError(Where(file_, node_) + ": " + (path_.empty() ? std::string("the document") : path_) +
                     ": expected a mapping, got " + Describe(node_));
  }
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!seen.insert(key).second) {
      throw InputError(Where(file_, kv.first) + ": " + KeyPath(key) + ": duplicate key");
    }
  }
}

std::vector<std::string> MapReader::Keys() const {
  std::vector<std::string> keys;
  for (const auto& kv : node_) keys.push_back(kv.first.Scalar());
  return keys;
}

namespace {

KeyObserver g_key_observer = nullptr;

// "scenarios[2].reference" -> "scenarios[].reference".
std::string Place(const std::string& path) {
  std::string place;
  for (std::size_t i = 0; i < path.size(); ++i) {
    place += path[i];
    if (path[i] == '[') {
      while (i + 1 < path.size() && path[i + 1] != ']') ++i;
    }
  }
  return place;
}

}  // namespace

void SetKeyObserver(KeyObserver observer) { g_key_observer = observer; }

void MapReader::Asked(const std::string& key) const {
  if (std::find(asked_.begin(), asked_.end(), key) == asked_.end()) asked_.push_back(key);
  if (g_key_observer) g_key_observer(file_, Place(path_), key);
}

bool MapReader::Has(const std::string& key) const {
  Asked(key);
  return static_cast<bool>(node_[key]);
}

std::string MapReader::Locate(const std::string& key) const {
  // Point at the key's value when it exists, else at the mapping.
  for (const auto& kv : node_) {
    if (kv.first.Scalar() == key) return Where(file_, kv.second) + ": " + KeyPath(key);
  }
  return Where(file_, node_) + ": " + KeyPath(key);
}

void MapReader::Fail(const std::string& key, const std::string& problem) const {
  throw InputError(Locate(key) + ": " + problem);
}

void MapReader::FailMissing(const std::string& key) const { Fail(key, "missing required key"); }

YAML::Node MapReader::Scalar(const std::string& key) {
  used_.insert(key);
  YAML::Node n = node_[key];
  if (!n.IsScalar()) Fail(key, "expected a scalar, got " + Describe(n));
  return n;
}

bool MapReader::Read(const std::string& key, double* out) {
  if (!Has(key)) return false;
  const YAML::Node n = Scalar(key);
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    Fail(key, "expected a number, got " + Describe(n));
  }
  if (!std::isfinite(v)) Fail(key, "expected a finite number, got " + Describe(n));
  *out = v;
  return true;
}

bool MapReader::Read(const std::string& key, int* out) {
  if (!Has(key)) return false;
  const YAML::Node n = Scalar(key);
  try {
    *out = n.as<int>();
  } catch (const YAML::Exception&) {
    Fail(key, "expected an integer, got " + Describe(n));
  }
  return true;
}

bool ParseUint64(const std::string& text, std::uint64_t* out) {
  const bool digits = !text.empty() && text.size() <= 20 &&
                      std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits) return false;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE) return false;
  *out = static_cast<std::uint64_t>(v);
  return true;
}

bool MapReader::Read(const std::string& key, std::uint64_t* out) {
  if (!Has(key)) return false;
  const YAML::Node n = Scalar(key);
  if (!ParseUint64(n.Scalar(), out)) {
    Fail(key, "expected a whole number from 0 to 18446744073709551615, got " + Describe(n));
  }
  return true;
}

bool MapReader::Read(const std::string& key, bool* out) {
  if (!Has(key)) return false;
  const YAML::Node n = Scalar(key);
  try {
    *out = n.as<bool>();
  } catch (const YAML::Exception&) {
    Fail(key, "expected true or false, got " + Describe(n));
  }
  return true;
}

bool MapReader::Read(const std::string& key, std::string* out) {
  if (!Has(key)) return false;
  *out = Scalar(key).Scalar();
  return true;
}

bool MapReader::Read(const std::string& key, std::optional<double>* out) {
  if (!Has(key)) return false;
  if (node_[key].IsNull()) {
    used_.insert(key);
    out->reset();
    return true;
  }
  double v = 0;
  Read(key, &v);
  *out = v;
  return true;
}

MapReader MapReader::Map(const std::string& key) {
  Asked(key);
  used_.insert(key);
  return MapReader(node_[key], KeyPath(key), file_);
}

YAML::Node MapReader::Node(const std::string& key) {
  Asked(key);
  used_.insert(key);
  return node_[key];
}

void MapReader::Finish() const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (used_.count(key)) continue;
    const std::string nearest = NearestWord(key, asked_);
    const std::string known = fmt::format("{}", fmt::join(asked_, ", "));
    throw InputError(Where(file_, kv.first) + ": " + KeyPath(key) + ": unknown key" +
                     (nearest.empty() ? "" : "; did you mean '" + nearest + "'?") +
                     (known.empty() ? " (nothing is read here)" : " (the keys here: " + known + ")"));
  }
}

void RequirePositive(MapReader& r, const std::string& key, double value) {
  if (!(value > 0)) r.Fail(key, fmt::format("must be > 0, got {}", value));
}

void RequireNonNegative(MapReader& r, const std::string& key, double value) {
  if (!(value >= 0)) r.Fail(key, fmt::format("must be >= 0, got {}", value));
}

std::uint64_t ParseSeedOption(const std::string& text) {
  std::uint64_t seed = 0;
  if (!ParseUint64(text, &seed)) {
    throw InputError("--seed: expected a whole number from 0 to 18446744073709551615, got '" + text + "'");
  }
  return seed;
}

std::vector<std::string> ReadNameList(MapReader& r, const std::string& key) {
  const YAML::Node list = r.Node(key);
  if (!list.IsSequence() || list.size() == 0) r.Fail(key, "expected a non-empty list of names, got " + Describe(list));
  std::vector<std::string> names;
  for (const YAML::Node& item : list) {
    if (!item.IsScalar()) {
      throw InputError(Where(r.file(), item) + ": " + r.KeyPath(key) + ": expected a name, got " + Describe(item));
    }
    names.push_back(item.Scalar());
  }
  return names;
}

std::vector<double> ReadNumberList(MapReader& r, const std::string& key, std::size_t count) {
  const YAML::Node list = r.Node(key);
  if (!list.IsSequence() || list.size() != count) {
    r.Fail(key, fmt::format("expected a list of {} numbers, got {}", count, Describe(list)));
  }
  std::vector<double> numbers;
  for (const YAML::Node& item : list) {
    double v = std::nan("");
    try {
      if (item.IsScalar()) v = item.as<double>();
    } catch (const YAML::Exception&) {
    }
    if (!std::isfinite(v)) {
      throw InputError(Where(r.file(), item) + ": " + r.KeyPath(key) + ": expected a finite number, got " + Describe(item));
    }
    numbers.push_back(v);
  }
  return numbers;
}

}  // namespace twbmr
