#pragma once
// An independent reader for the grouped formats: Debian's python3-meshio reads a file and
// check_meshio_groups.py dumps points, cell blocks and sets as text, parsed here. Missing
// python3-meshio is a failure, not a skip (tools/setup installs it).

#include <gtest/gtest.h>

#include <charconv>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace hexforge::storage::test {

struct MeshioCells {
  std::string type;  // "hexahedron", "quad", "vertex"
  std::vector<std::vector<std::uint32_t>> cells;
};

struct MeshioGroups {
  std::vector<std::array<double, 3>> points;
  std::vector<MeshioCells> blocks;
  std::map<std::string, std::map<std::size_t, std::vector<std::uint32_t>>> cellSets;  // name -> block -> indices
  std::map<std::string, std::vector<std::uint32_t>> pointSets;
};

inline std::string percentDecoded(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size()) {
      out += char(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// Fails the test (returns an empty dump) when meshio is missing or cannot read the file.
inline MeshioGroups readWithMeshioGroups(const std::filesystem::path& file, const ScratchDir& dir) {
  MeshioGroups d;
  if (std::system("/usr/bin/python3 -c 'import meshio' >/dev/null 2>&1") != 0) {
    ADD_FAILURE() << "python3-meshio is not installed (tools/setup installs it)";
    return d;
  }
  const auto dump = dir / (file.filename().string() + ".meshio.txt");
  const std::string command = std::string("/usr/bin/python3 '") + HEXFORGE_MESHIO_GROUPS_SCRIPT + "' '" +
                              file.string() + "' '" + dump.string() + "'";
  if (std::system(command.c_str()) != 0) {
    ADD_FAILURE() << "meshio could not read " << file << ": " << command;
    return d;
  }
  std::istringstream in(readText(dump));
  for (std::string word; in >> word;) {
    std::size_t n = 0;
    if (word == "points") {
      in >> n;
      for (std::size_t i = 0; i < n; ++i) {
        std::array<double, 3> p{};
        for (auto& c : p) {
          std::string s;
          in >> s;
          std::from_chars(s.data(), s.data() + s.size(), c);
        }
        d.points.push_back(p);
      }
    } else if (word == "cells") {
      MeshioCells block;
      std::size_t width = 0;
      in >> block.type >> n >> width;
      for (std::size_t i = 0; i < n; ++i) {
        std::vector<std::uint32_t> cell(width);
        for (auto& v : cell) in >> v;
        block.cells.push_back(cell);
      }
      d.blocks.push_back(block);
    } else if (word == "cellset") {
      std::string name;
      std::size_t block = 0;
      in >> name >> block >> n;
      auto& indices = d.cellSets[percentDecoded(name)][block];
      for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t v = 0;
        in >> v;
        indices.push_back(v);
      }
    } else if (word == "pointset") {
      std::string name;
      in >> name >> n;
      auto& indices = d.pointSets[percentDecoded(name)];
      for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t v = 0;
        in >> v;
        indices.push_back(v);
      }
    } else {
      ADD_FAILURE() << "unexpected word in the meshio dump: " << word;
      break;
    }
  }
  return d;
}

}  // namespace hexforge::storage::test
