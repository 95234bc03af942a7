#include "hexforge/kernel/parameters.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace hexforge::kernel {

namespace {

void appendString(std::string& out, const std::string& s) {
  out += '"';
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += char(c);
        }
    }
  }
  out += '"';
}

void appendReal(std::string& out, double d) {
  // JSON has no NaN/inf: parameters never hold them (completeParameters refuses them).
  char buf[40];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, std::isfinite(d) ? d : 0.0);
  std::string text(buf, end);
  // Keep the type through a round trip: a double always shows a '.' or an exponent.
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  out += text;
}

void appendValue(std::string& out, const ParamValue& v) {
  if (const bool* b = std::get_if<bool>(&v)) {
    out += *b ? "true" : "false";
  } else if (const std::int64_t* i = std::get_if<std::int64_t>(&v)) {
    out += std::to_string(*i);
  } else if (const double* d = std::get_if<double>(&v)) {
    appendReal(out, *d);
  } else if (const Vec3* p = std::get_if<Vec3>(&v)) {
    out += '[';
    for (int k = 0; k < 3; ++k) {
      if (k) out += ',';
      appendReal(out, (*p)[k]);
    }
    out += ']';
  } else {
    appendString(out, std::get<std::string>(v));
  }
}

template <class T, class Fn>
void appendList(std::string& out, const char* key, const std::vector<T>& items, Fn&& each, bool& first) {
  if (items.empty()) return;
  out += first ? "" : ",";
  first = false;
  out += '"';
  out += key;
  out += "\":[";
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) out += ',';
    each(items[i]);
  }
  out += ']';
}

}  // namespace

std::string toJson(const ParamValue& value) {
  std::string out;
  appendValue(out, value);
  return out;
}

std::string toJson(const Parameters& params) {
  std::string out = "{";
  bool first = true;
  for (const auto& [name, value] : params) {  // std::map: sorted keys
    if (!first) out += ',';
    first = false;
    appendString(out, name);
    out += ':';
    appendValue(out, value);
  }
  return out + "}";
}

std::string toJson(const Selection& s) {
  std::string out = "{";
  bool first = true;
  appendList(out, "hexes", s.hexes, [&](HexId h) { out += std::to_string(h); }, first);
  appendList(out, "faces", s.faces, [&](const FaceRef& f) {
    out += "[" + std::to_string(f.hex) + "," + std::to_string(int(f.face)) + "]";
  }, first);
  appendList(out, "edges", s.edges, [&](const std::pair<VertexId, VertexId>& e) {
    out += "[" + std::to_string(e.first) + "," + std::to_string(e.second) + "]";
  }, first);
  appendList(out, "vertices", s.vertices, [&](VertexId v) { out += std::to_string(v); }, first);
  return out + "}";
}

}  // namespace hexforge::kernel
