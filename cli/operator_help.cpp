#include "operator_help.hpp"

#include <cstdio>

#include "hexforge/kernel/operator_arguments.hpp"

namespace hexforge::cli {

namespace {

const char* typeName(kernel::ParamType t) {
  switch (t) {
    case kernel::ParamType::Bool: return "bool";
    case kernel::ParamType::Int: return "int";
    case kernel::ParamType::Real: return "real";
    case kernel::ParamType::String: return "string";
    case kernel::ParamType::Vec3: return "vec3 x,y,z";
  }
  return "?";
}

std::string shortId(const std::string& id) { return id.rfind("core.", 0) == 0 ? id.substr(5) : id; }

}  // namespace

std::string operatorSummaryLine(const kernel::OperatorDeclaration& d) {
  char line[256];
  std::snprintf(line, sizeof line, "  %-22s %s", d.id.c_str(), d.label.c_str());
  return line;
}

std::string operatorHelp(const kernel::OperatorDeclaration& d, const std::string& plugin) {
  std::string out = d.id + " — " + d.label + "  (plugin " + plugin + ")\n\n  " + d.description + "\n\n";
  out += "Selection: " + kernel::describeSelectionKinds(d.accepts) + (d.selectionRequired ? " (required)" : "") + "\n";
  if (!d.shortcut.empty()) out += "GUI key: " + d.shortcut + "\n";
  if (d.mayInvertElements) out += "May invert elements when told to (the event records it).\n";
  out += "Parameters:";
  if (d.parameters.empty()) out += " none";
  out += "\n";
  for (const auto& p : d.parameters) {
    std::string range;
    if (p.min || p.max)
      range = " in [" + (p.min ? kernel::toJson(*p.min) : std::string("-inf")) + ", " +
              (p.max ? kernel::toJson(*p.max) : std::string("inf")) + "]";
    if (!p.choices.empty()) {
      range = " one of";
      for (const auto& c : p.choices) range += " " + c;
    }
    const auto* text = std::get_if<std::string>(&p.defaultValue);
    const std::string defaultText =
        text && text->empty() ? ", no default" : ", default " + kernel::formatParameterValue(p.defaultValue);
    out += "  " + p.name + " (" + typeName(p.type) + range + defaultText + ")  " + p.help + "\n";
  }
  out += "\nExample: hexforge apply PROJECT.hexf " + shortId(d.id);
  if (d.accepts & kernel::kSelectHexes) out += " hexes=0";
  else if (d.accepts & (kernel::kSelectBoundaryFaces | kernel::kSelectFaces)) out += " faces=0:1";
  else if (d.accepts & kernel::kSelectEdges) out += " edges=0-1";
  else if (d.accepts & kernel::kSelectVertices) out += " vertices=0";
  for (const auto& p : d.parameters) {
    // An empty string default means "you must say": the example shows a placeholder.
    const auto* text = std::get_if<std::string>(&p.defaultValue);
    out += " " + p.name + "=" + (text && text->empty() ? "NAME" : kernel::formatParameterValue(p.defaultValue));
  }
  return out + "\n";
}

}  // namespace hexforge::cli
