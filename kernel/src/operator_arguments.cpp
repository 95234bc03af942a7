#include "hexforge/kernel/operator_arguments.hpp"

#include <algorithm>

#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hexforge::kernel {

namespace {


[[noreturn]] void bad(const std::string& word, const std::string& expected) {
  throw std::invalid_argument("'" + word + "': " + expected);
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const auto comma = s.find(',', start);
    out.push_back(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::uint32_t parseId(const std::string& word, const std::string& text) {
  std::uint64_t v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty() || v >= kNone)
    bad(word, "'" + text + "' is not an element id");
  return std::uint32_t(v);
}

double parseReal(const std::string& text, bool& ok) {
  double v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  ok = ec == std::errc() && end == text.data() + text.size() && !text.empty() && std::isfinite(v);
  return v;
}

ParamValue parseValue(const std::string& word, const ParamDeclaration& p, const std::string& text) {
  switch (p.type) {
    case ParamType::Bool:
      if (text == "true" || text == "1" || text == "yes" || text == "on") return true;
      if (text == "false" || text == "0" || text == "no" || text == "off") return false;
      bad(word, p.name + " is a boolean (true/false)");
    case ParamType::Int: {
      std::int64_t v = 0;
      auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || end != text.data() + text.size() || text.empty()) bad(word, p.name + " is an integer");
      return v;
    }
    case ParamType::Real: {
      bool ok = false;
      const double v = parseReal(text, ok);
      if (!ok) bad(word, p.name + " is a finite number");
      return v;
    }
    case ParamType::String:
      return text;
    case ParamType::Vec3: {
      const auto parts = splitList(text);
      Vec3 v;
      bool ok = parts.size() == 3;
      for (std::size_t k = 0; ok && k < 3; ++k) v[int(k)] = parseReal(parts[k], ok);
      if (!ok) bad(word, p.name + " is a vector of three finite numbers, e.g. " + p.name + "=0.5,0,0");
      return v;
    }
  }
  bad(word, "unknown parameter type");
}

}  // namespace

std::string formatParameterValue(const ParamValue& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  std::string text = toJson(v);
  // A vector is written x,y,z on a line: the JSON array without its brackets.
  if (std::holds_alternative<Vec3>(v)) text = text.substr(1, text.size() - 2);
  return text;
}

namespace {

bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

}  // namespace

OperatorArguments parseOperatorArguments(const OperatorDeclaration& decl, const std::vector<std::string>& words) {
  OperatorArguments out;
  std::vector<std::string> selectionKeys;  // given once each, like parameters: no silent merge
  for (std::size_t w = 0; w < words.size(); ++w) try {
    const std::string& word = words[w];
    const auto eq = word.find('=');
    if (eq == std::string::npos || eq == 0) bad(word, "expected name=value");
    const std::string name = word.substr(0, eq), value = word.substr(eq + 1);
    auto& sel = out.selection;
    if (name == "hexes" || name == "vertices" || name == "faces" || name == "edges") {
      if (std::find(selectionKeys.begin(), selectionKeys.end(), name) != selectionKeys.end())
        bad(word, name + " is given twice (list them once: " + name + "=A,B)");
      selectionKeys.push_back(name);
    }
    if (name == "hexes") {
      for (const auto& t : splitList(value)) sel.hexes.push_back(parseId(word, t));
    } else if (name == "vertices") {
      for (const auto& t : splitList(value)) sel.vertices.push_back(parseId(word, t));
    } else if (name == "faces") {
      for (const auto& t : splitList(value)) {
        const auto colon = t.find(':');
        if (colon == std::string::npos) bad(word, "a face is HEX:LOCALFACE, e.g. 12:3");
        const std::uint32_t face = parseId(word, t.substr(colon + 1));
        if (face > 5) bad(word, "local face " + std::to_string(face) + " is not 0..5");
        sel.faces.push_back({parseId(word, t.substr(0, colon)), std::uint8_t(face)});
      }
    } else if (name == "edges") {
      for (const auto& t : splitList(value)) {
        const auto dash = t.find('-');
        if (dash == std::string::npos) bad(word, "an edge is VERTEX-VERTEX, e.g. 4-5");
        sel.edges.push_back({parseId(word, t.substr(0, dash)), parseId(word, t.substr(dash + 1))});
      }
    } else {
      const ParamDeclaration* p = nullptr;
      for (const auto& d : decl.parameters)
        if (d.name == name) p = &d;
      if (!p) {
        std::string list;
        for (const auto& d : decl.parameters) list += (list.empty() ? "" : ", ") + d.name;
        bad(word, decl.id + " has no parameter '" + name + "'" +
                      (list.empty() ? " (it takes none)" : " (parameters: " + list + ")") +
                      "; selections are hexes=, faces=, edges=, vertices=");
      }
      if (out.parameters.count(name)) bad(word, name + " is given twice");
      out.parameters[name] = parseValue(word, *p, value);
    }
  } catch (const std::invalid_argument& e) {
    throw ArgumentError(w, e.what());  // the index lets a journal point at the column
  }
  return out;
}

std::vector<std::string> formatOperatorArguments(const OperatorDeclaration& decl,
                                                 const Parameters& parameters,
                                                 const Selection& s) {
  std::vector<std::string> out;
  auto join = [](const auto& items, auto&& fmt) {
    std::string text;
    for (const auto& x : items) text += (text.empty() ? "" : ",") + fmt(x);
    return text;
  };
  if (!s.hexes.empty()) out.push_back("hexes=" + join(s.hexes, [](auto h) { return std::to_string(h); }));
  if (!s.faces.empty())
    out.push_back("faces=" + join(s.faces, [](const FaceRef& f) {
                    return std::to_string(f.hex) + ":" + std::to_string(int(f.face));
                  }));
  if (!s.edges.empty())
    out.push_back("edges=" + join(s.edges, [](const auto& e) {
                    return std::to_string(e.first) + "-" + std::to_string(e.second);
                  }));
  if (!s.vertices.empty()) out.push_back("vertices=" + join(s.vertices, [](auto v) { return std::to_string(v); }));
  for (const auto& p : decl.parameters) {
    auto it = parameters.find(p.name);
    if (it == parameters.end()) continue;
    // Compare through completeParameters' normal form: a Real default 1 equals 1.0.
    ParamValue def = p.defaultValue;
    if (p.type == ParamType::Real)
      if (const auto* i = std::get_if<std::int64_t>(&def)) def = double(*i);
    // Bits, not ==: -0.0 equals a default 0.0 but need not replay the same.
    const auto* d = std::get_if<double>(&it->second);
    const auto* dd = std::get_if<double>(&def);
    const auto* w = std::get_if<Vec3>(&it->second);
    const auto* wd = std::get_if<Vec3>(&def);
    const bool isDefault = d && dd   ? sameBits(*d, *dd)
                           : w && wd ? sameBits((*w)[0], (*wd)[0]) && sameBits((*w)[1], (*wd)[1]) && sameBits((*w)[2], (*wd)[2])
                                     : it->second == def;
    if (isDefault) continue;
    out.push_back(p.name + "=" + formatParameterValue(it->second));
  }
  return out;
}

}  // namespace hexforge::kernel
