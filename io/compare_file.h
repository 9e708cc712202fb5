// The summary `twbmr compare` writes (DIR/compare.yaml), read and written
// here only: per metric, each controller's median over the seeds with its
// bootstrap 95 % interval, and the Mann-Whitney U and p between the first
// two controllers. A claims file's study claims read it.
#pragma once

#include <string>
#include <vector>

namespace twbmr {

struct CompareStudy {
  std::string job;
  std::vector<std::string> controllers;
  int seeds = 0;
  struct Cell {
    std::string controller;
    double median = 0, low = 0, high = 0;
  };
  struct Row {
    std::string metric;
    std::vector<Cell> cells;  // in the controllers' order
    double u = 0, p = 1;
    bool exact = false;
    const Cell* Find(const std::string& controller) const {
      for (const Cell& c : cells) {
        if (c.controller == controller) return &c;
      }
      return nullptr;
    }
  };
  std::vector<Row> rows;
  std::vector<unsigned long long> seed_list;

  const Row* Find(const std::string& metric) const {
    for (const Row& r : rows) {
      if (r.metric == metric) return &r;
    }
    return nullptr;
  }
};

// yaml-cpp's emitter.
std::string FormatCompareStudy(const CompareStudy& s);
// InputError naming the file, line and key.
CompareStudy ReadCompareStudy(const std::string& path);

}  // namespace twbmr
