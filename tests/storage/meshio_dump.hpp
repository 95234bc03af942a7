#pragma once
// Runs check_meshio_sets.py (Debian's python3-meshio, plus netCDF4 for Exodus side sets)
// on a file and parses what it printed, so tests can compare an independent reader's view
// with what Hexforge wrote.

#include <gtest/gtest.h>

#include <array>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "test_support.hpp"

namespace hexforge::storage::test {

struct MeshioGroupsDump {
  std::vector<std::array<double, 3>> points;
  std::vector<std::pair<std::string, std::vector<std::array<std::uint32_t, 8>>>> cells;  // blocks in order
  std::map<std::string, std::vector<double>> cellData, pointData;
  std::map<std::string, std::vector<std::uint32_t>> pointSets;
  std::vector<std::string> blockNames;                                                   // Exodus only
  std::map<std::string, std::vector<std::pair<std::uint32_t, int>>> sideSets;          // element, side
};

inline std::string unquoted(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size()) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

inline double dumpDouble(const std::string& s) {
  double v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_TRUE(ec == std::errc() && p == s.data() + s.size()) << s;
  return v;
}

inline MeshioGroupsDump readWithMeshioSets(const std::filesystem::path& file, const ScratchDir& dir) {
  const auto dump = dir / (file.filename().string() + ".txt");
  const std::string command = std::string("/usr/bin/python3 '") + HEXFORGE_MESHIO_SETS_SCRIPT + "' '" +
                              file.string() + "' '" + dump.string() + "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  MeshioGroupsDump d;
  std::istringstream in(readText(dump));
  std::size_t n = 0;
  std::string name, value;
  for (std::string word; in >> word;) {
    if (word == "points") {
      in >> n;
      for (std::size_t i = 0; i < n; ++i) {
        std::array<double, 3> p;
        for (auto& c : p) {
          in >> value;
          c = dumpDouble(value);
        }
        d.points.push_back(p);
      }
    } else if (word == "cells") {
      in >> name >> n;
      auto& list = d.cells.emplace_back(name, std::vector<std::array<std::uint32_t, 8>>{}).second;
      for (std::size_t i = 0; i < n; ++i) {
        std::array<std::uint32_t, 8> hex;
        for (auto& v : hex) in >> v;
        list.push_back(hex);
      }
    } else if (word == "celldata" || word == "pointdata") {
      in >> name >> n;
      auto& values = (word == "celldata" ? d.cellData : d.pointData)[unquoted(name)];
      for (std::size_t i = 0; i < n; ++i) {
        in >> value;
        values.push_back(dumpDouble(value));
      }
    } else if (word == "pointset") {
      in >> name >> n;
      auto& list = d.pointSets[unquoted(name)];
      list.resize(n);
      for (auto& v : list) in >> v;
    } else if (word == "block") {
      in >> name;
      d.blockNames.push_back(unquoted(name));
    } else if (word == "sideset") {
      in >> name >> n;
      auto& list = d.sideSets[unquoted(name)];
      list.resize(n);
      for (auto& [e, s] : list) in >> e >> s;
    } else {
      ADD_FAILURE() << "unexpected word in meshio dump: " << word;
      break;
    }
  }
  return d;
}

}  // namespace hexforge::storage::test
