#include "io/gain_export.h"

#include <cctype>
#include <set>
#include <iterator>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "io/yaml_writer.h"

namespace twbmr {
namespace {

const char* TypeName(ControllerType t) { return t == ControllerType::kFtsmc ? "ftsmc" : "hsmc"; }

std::string Provenance(const DeployedController& c) {
  return fmt::format("gains {} (cost {}); job {} ({}{}); twbmr {}", c.set.path, c.set.cost.empty() ? "not recorded" : c.set.cost,
                     c.job_file, c.job_hash,
                     c.set.job_hash.empty() ? ", no hash recorded in the gain file"
                     : c.set.job_hash == c.job_hash ? ", the job the set was tuned on"
                                                    : ", not the job the set was tuned on (" + c.set.job_hash + ")",
                     TWBMR_VERSION);
}

// The parameter tree of ros2 and json. JSON is YAML's flow style with every
// string double-quoted, so one emitter writes both.
class ParameterEmitter {
 public:
  explicit ParameterEmitter(bool json) : json_(json) {
    if (json_) out_.SetMapFormat(YAML::Flow);
  }
  YAML::Emitter& out() { return out_; }
  void Key(const char* key) {
    out_ << YAML::Key;
    if (json_) out_ << YAML::DoubleQuoted;
    out_ << key << YAML::Value;
  }
  void Float(const char* key, double value) {
    Key(key);
    out_ << YamlFloat{value};
  }
  void Int(const char* key, int value) {
    Key(key);
    out_ << value;
  }
  void String(const char* key, const char* value) {
    Key(key);
    out_ << YAML::DoubleQuoted << value;
  }

 private:
  bool json_;
  YAML::Emitter out_;
};

void EmitParameters(ParameterEmitter& e, const DeployedController& c) {
  const std::array<double, kNumGains> gains = c.set.gains.ToArray();
  for (int i = 0; i < kNumGains; ++i) e.Float(kGainNames[i], gains[i]);
  const ControllerOptions& o = c.controller;
  e.String("type", TypeName(o.type));
  e.Float("Ts", o.Ts);
  e.Int("q1", o.q1);
  e.Int("p1", o.p1);
  e.Int("q2", o.q2);
  e.Int("p2", o.p2);
  e.Float("eps", o.eps);
  e.Float("boundary_layer", o.boundary_layer);
  // No limit has no number a ROS 2 double parameter or JSON can carry
  // portably: the key is left out, and the header says it with a flag.
  if (o.torque_limit) e.Float("torque_limit", *o.torque_limit);
  // The measurement filter: each filtered channel's cutoff, and its
  // coefficient a for this Ts, so that firmware runs the simulator's filter.
  if (AnyLowpass(o.lowpass)) {
    for (const bool coefficient : {false, true}) {
      e.Key(coefficient ? "lowpass_a" : "lowpass");
      e.out() << YAML::BeginMap;
      for (int i = 0; i < kStateSize; ++i) {
        if (o.lowpass[i] > 0) e.Float(kStateNames[i], coefficient ? LowpassCoefficient(o.lowpass[i], o.Ts) : o.lowpass[i]);
      }
      e.out() << YAML::EndMap;
    }
  }
  e.Key("plant");
  e.out() << YAML::BeginMap;
  for (int i = 0; i < kNumPlantParams; ++i) e.Float(kPlantParamNames[i], PlantParamAt(c.plant, i));
  e.out() << YAML::EndMap;
}

std::string FormatParameterTree(const DeployedController& c, const std::string& name, bool json) {
  ParameterEmitter e(json);
  if (!json) {
    e.out() << YAML::Comment("ROS 2 parameters exported by twbmr: " + Provenance(c) +
                             (c.controller.torque_limit ? "" : ". No torque limit: torque_limit is left out."));
  }
  e.out() << YAML::BeginMap;
  e.Key(name.c_str());
  e.out() << YAML::BeginMap;
  e.Key("ros__parameters");
  e.out() << YAML::BeginMap;
  EmitParameters(e, c);
  e.out() << YAML::EndMap << YAML::EndMap << YAML::EndMap;
  return std::string(e.out().c_str()) + "\n";
}

// A line comment of text: no line break can end it early, so nothing of
// text is ever read as code.
std::string CommentText(const std::string& text) {
  std::string c;
  for (const char ch : text) c += static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f ? ' ' : ch;
  return c;
}

// text as a C++ string literal: quotes and backslashes escaped, every other
// byte outside printable ASCII as a three-digit octal escape (which, unlike
// \x, cannot swallow the digits after it).
std::string CppStringLiteral(const std::string& text) {
  std::string q = "\"";
  for (const char ch : text) {
    const unsigned char u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') q += std::string("\\") + ch;
    else if (u < 0x20 || u >= 0x7f || ch == '?') q += fmt::format("\\{:03o}", u);  // '?': no trigraph either
    else q += ch;
  }
  return q + "\"";
}

// C++ has no emitter library; the header is a list of constexpr lines whose
// numbers come from the same YamlFloatText as every YAML file (each is also a
// C++ double literal that the compiler rounds back to the same bits).
std::string FormatHeader(const DeployedController& c, const std::string& name) {
  fmt::memory_buffer b;
  auto o = std::back_inserter(b);
  const ControllerOptions& opt = c.controller;
  const std::string provenance = Provenance(c);
  fmt::format_to(o, "// Controller exported by twbmr: {}.\n", CommentText(provenance));
  fmt::format_to(o, "// Generated by `twbmr export --format cpp`; edit the gain file, not this header.\n");
  fmt::format_to(o, "#pragma once\n\n#include <limits>\n\nnamespace {} {{\n\n", name);
  fmt::format_to(o, "// Where these numbers come from.\nconstexpr const char kProvenance[] = {};\n\n", CppStringLiteral(provenance));
  fmt::format_to(o, "// The 13 gains (paper Table 1), in twbmr's order.\nstruct Gains {{\n");
  const std::array<double, kNumGains> gains = c.set.gains.ToArray();
  for (int i = 0; i < kNumGains; ++i) {
    fmt::format_to(o, "  static constexpr double {} = {};\n", kGainNames[i], YamlFloatText(gains[i]));
  }
  fmt::format_to(o, "}};\nconstexpr int kNumGains = {};\nconstexpr double kGains[kNumGains] = {{", kNumGains);
  for (int i = 0; i < kNumGains; ++i) fmt::format_to(o, "{}Gains::{}", i ? ", " : "", kGainNames[i]);
  fmt::format_to(o, "}};\n\n// Controller options.\nstruct Controller {{\n");
  fmt::format_to(o, "  static constexpr bool is_ftsmc = {};  // type: {}\n", opt.type == ControllerType::kFtsmc, TypeName(opt.type));
  fmt::format_to(o, "  static constexpr double Ts = {};  // s, sample period\n", YamlFloatText(opt.Ts));
  fmt::format_to(o, "  static constexpr int q1 = {}, p1 = {}, q2 = {}, p2 = {};  // terminal exponents q/p\n", opt.q1, opt.p1,
                 opt.q2, opt.p2);
  fmt::format_to(o, "  static constexpr double eps = {};\n", YamlFloatText(opt.eps));
  fmt::format_to(o, "  static constexpr double boundary_layer = {};\n", YamlFloatText(opt.boundary_layer));
  fmt::format_to(o, "  static constexpr bool has_torque_limit = {};\n", opt.torque_limit.has_value());
  fmt::format_to(o, "  static constexpr double torque_limit = {};  // N m per wheel\n}};\n\n",
                 opt.torque_limit ? YamlFloatText(*opt.torque_limit) : "std::numeric_limits<double>::infinity()");
  fmt::format_to(o, "// The measurement filter on what the controller is handed, h_k, by state channel\n"
                    "// (x y beta alpha v alpha_dot beta_dot): y_0 = h_0, y_k = y_{{k-1}} + a[i] (h_k - y_{{k-1}});\n"
                    "// a = 1 - exp(-2 pi cutoff_hz Ts), and 1 (unfiltered) where cutoff_hz is 0.\n"
                    "struct Filter {{\n  static constexpr int kChannels = {};\n  static constexpr double cutoff_hz[kChannels] = {{",
                 kStateSize);
  for (int i = 0; i < kStateSize; ++i) fmt::format_to(o, "{}{}", i ? ", " : "", YamlFloatText(opt.lowpass[i]));
  fmt::format_to(o, "}};\n  static constexpr double a[kChannels] = {{");
  for (int i = 0; i < kStateSize; ++i) {
    fmt::format_to(o, "{}{}", i ? ", " : "", YamlFloatText(LowpassCoefficient(opt.lowpass[i], opt.Ts)));
  }
  fmt::format_to(o, "}};\n}};\n\n");
  fmt::format_to(o, "// The controller's nominal model (SI units).\nstruct Plant {{\n");
  for (int i = 0; i < kNumPlantParams; ++i) {
    fmt::format_to(o, "  static constexpr double {} = {};\n", kPlantParamNames[i], YamlFloatText(PlantParamAt(c.plant, i)));
  }
  fmt::format_to(o, "}};\n\n}}  // namespace {}\n", name);
  return fmt::to_string(b);
}

}  // namespace

bool ParseExportFormat(const std::string& text, ExportFormat* out) {
  if (text == "ros2") *out = ExportFormat::kRos2;
  else if (text == "json") *out = ExportFormat::kJson;
  else if (text == "cpp") *out = ExportFormat::kCpp;
  else return false;
  return true;
}

std::string ExportNameProblem(const std::string& name) {
  // C++20's keywords and alternative tokens, and names a C++ program may not
  // take for a namespace of its own.
  static const std::set<std::string> kTaken = {
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch",
      "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr",
      "constinit", "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete",
      "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for",
      "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq",
      "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register", "reinterpret_cast",
      "requires", "return", "short", "signed", "sizeof", "static", "static_assert", "static_cast", "struct",
      "switch", "template", "this", "thread_local", "throw", "true", "try", "typedef", "typeid", "typename",
      "union", "unsigned", "using", "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq",
      "std", "posix", "linux", "unix", "i386", "main"};
  if (name.empty()) return "is empty";
  if (std::isdigit(static_cast<unsigned char>(name[0]))) return "starts with a digit";
  for (const char ch : name) {
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_')) {
      return "is not an identifier ([A-Za-z_][A-Za-z0-9_]*)";
    }
  }
  if (kTaken.count(name)) return "is a C++ keyword or a name C++ keeps (std, posix, linux, unix, main)";
  if (name.find("__") != std::string::npos || (name[0] == '_' && std::isupper(static_cast<unsigned char>(name[1])))) {
    return "is reserved for the compiler (it holds `__` or starts with `_` and a capital letter)";
  }
  return "";
}

std::string FormatExport(const DeployedController& c, ExportFormat format, const std::string& name) {
  switch (format) {
    case ExportFormat::kRos2: return FormatParameterTree(c, name, false);
    case ExportFormat::kJson: return FormatParameterTree(c, name, true);
    case ExportFormat::kCpp: return FormatHeader(c, name);
  }
  return {};
}

}  // namespace twbmr
