#include "io/figures_file.h"

#include <algorithm>
#include <iterator>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "io/run_csv.h"
#include "io/yaml_reader.h"

namespace twbmr {
namespace {

// A path below the report's folder whose every part is letters, digits and
// `_ . + -`, not starting with a dot, so that it reaches nowhere else and
// reads the same in Markdown and gnuplot.
bool IsFolderPath(const std::string& path, bool subfolders) {
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = std::min(path.find('/', begin), path.size());
    if (end == begin || path[begin] == '.') return false;
    for (std::size_t i = begin; i < end; ++i) {
      const char c = path[i];
      const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                         c == '.' || c == '+' || c == '-';
      if (!plain) return false;
    }
    if (end == path.size()) return true;
    if (!subfolders) return false;
    begin = end + 1;
  }
}

std::string ReadPictureFile(MapReader& r, bool subfolders) {
  std::string file;
  if (!r.Read("file", &file)) r.FailMissing("file");
  const bool png = file.size() > 4 && file.compare(file.size() - 4, 4, ".png") == 0;
  if (!png || !IsFolderPath(file, subfolders)) {
    r.Fail("file", std::string("expected a .png name of letters, digits and _.+- ") +
                       (subfolders ? "below the report's folder" : "in the report's folder") + ", got '" + file + "'");
  }
  return file;
}

// Text that may hold {SCENARIO.QUANTITY}.
std::string ReadText(MapReader& r, const std::string& key, bool required) {
  std::string text;
  if (!r.Read(key, &text) && required) r.FailMissing(key);
  if (!FigureReferences(text)) {
    r.Fail(key, fmt::format("'{}': braces must hold SCENARIO.QUANTITY with QUANTITY one of {}", text,
                            fmt::join(kFigureQuantities, ", ")));
  }
  return text;
}

template <class T>
std::vector<T> ReadList(MapReader& r, const std::string& key, T (*read)(MapReader)) {
  const YAML::Node list = r.Node(key);
  if (!list.IsSequence() || list.size() == 0) r.Fail(key, "expected a non-empty list, got " + Describe(list));
  std::vector<T> items;
  for (std::size_t i = 0; i < list.size(); ++i) {
    items.push_back(read(MapReader(list[i], fmt::format("{}[{}]", r.KeyPath(key), i), r.file())));
  }
  return items;
}

FigureCurve ReadCurve(MapReader r) {
  FigureCurve c;
  if (!r.Read("scenario", &c.scenario)) r.FailMissing("scenario");
  r.Read("x", &c.x);
  if (!r.Read("y", &c.y)) r.FailMissing("y");
  for (const char* axis : {"x", "y"}) {
    const std::string& column = *axis == 'x' ? c.x : c.y;
    if (RunCsvColumn(column) < 0) {
      r.Fail(axis, fmt::format("'{}' is not a column of the run CSV ({})", column, fmt::join(kRunCsvNames, ", ")));
    }
  }
  c.title = ReadText(r, "title", true);
  r.Read("dashed", &c.dashed);
  r.Read("thin", &c.thin);
  r.Finish();
  return c;
}

FigurePanel ReadPanel(MapReader r) {
  FigurePanel p;
  p.title = ReadText(r, "title", false);
  r.Read("xlabel", &p.xlabel);
  r.Read("ylabel", &p.ylabel);
  if (r.Has("xrange")) {
    const std::vector<double> range = ReadNumberList(r, "xrange", 2);
    if (!(range[0] < range[1])) r.Fail("xrange", "expected [low, high] with low < high");
    p.xrange = std::make_pair(range[0], range[1]);
  }
  p.curves = ReadList(r, "curves", &ReadCurve);
  r.Finish();
  return p;
}

FigureSpec ReadFigure(MapReader r) {
  FigureSpec f;
  f.where = Where(r.file(), r.node()) + ": " + r.path();
  f.file = ReadPictureFile(r, false);
  f.heading = ReadText(r, "heading", true);
  f.title = r.Has("title") ? ReadText(r, "title", true) : f.heading;
  if (r.Has("layout")) {
    const std::vector<double> layout = ReadNumberList(r, "layout", 2);
    const auto whole = [](double n) { return n >= 1 && n <= 8 && n == static_cast<int>(n); };
    if (!whole(layout[0]) || !whole(layout[1])) r.Fail("layout", "expected [rows, columns], whole numbers from 1 to 8");
    f.rows = static_cast<int>(layout[0]);
    f.cols = static_cast<int>(layout[1]);
  }
  f.panels = ReadList(r, "panels", &ReadPanel);
  if (static_cast<int>(f.panels.size()) > f.rows * f.cols) {
    r.Fail("panels", fmt::format("{} panels do not fit a {} by {} layout", f.panels.size(), f.rows, f.cols));
  }
  r.Finish();
  return f;
}

Picture ReadPicture(MapReader r) {
  Picture p;
  p.file = ReadPictureFile(r, true);
  if (!r.Read("heading", &p.heading)) r.FailMissing("heading");
  r.Finish();
  return p;
}

}  // namespace

std::optional<std::vector<std::pair<std::string, std::string>>> FigureReferences(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> refs;
  for (std::size_t open = text.find_first_of("{}"); open != std::string::npos; open = text.find_first_of("{}", open + 1)) {
    const std::size_t close = text.find('}', open);
    if (text[open] == '}' || close == std::string::npos) return std::nullopt;
    const std::string inside = text.substr(open + 1, close - open - 1);
    const std::size_t dot = inside.rfind('.');
    if (dot == std::string::npos || dot == 0) return std::nullopt;
    const std::string quantity = inside.substr(dot + 1);
    if (std::find(std::begin(kFigureQuantities), std::end(kFigureQuantities), quantity) == std::end(kFigureQuantities)) {
      return std::nullopt;
    }
    refs.emplace_back(inside.substr(0, dot), quantity);
    open = close;
  }
  return refs;
}

FiguresFile ReadFiguresFile(const std::string& path) {
  MapReader root(LoadYamlFile(path), "", path);
  FiguresFile f;
  f.file = path;
  if (!root.Has("figures") && !root.Has("pictures")) root.FailMissing("figures");
  if (root.Has("figures")) f.figures = ReadList(root, "figures", &ReadFigure);
  if (root.Has("pictures")) f.pictures = ReadList(root, "pictures", &ReadPicture);
  root.Finish();
  return f;
}

}  // namespace twbmr
