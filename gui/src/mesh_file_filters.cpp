#include "hexforge/gui/mesh_file_filters.hpp"

#include <QObject>
#include <QStringList>

#include "hexforge/storage/mesh_files.hpp"

namespace hexforge::gui {

namespace {

QString patterns(const std::vector<std::string>& extensions) {
  QStringList out;
  for (const auto& e : extensions) out << "*" + QString::fromStdString(e);
  return out.join(' ');
}

QString entry(const storage::MeshFormatInfo& f) {
  return QString::fromStdString(f.description) + " (" + patterns(f.extensions) + ")";
}

}  // namespace

QString meshOpenFilter() { return QObject::tr("Meshes (%1);;All files (*)").arg(patterns(storage::readableMeshExtensions())); }

QString meshSaveFilter() {
  QStringList out;
  for (const auto& f : storage::meshFormatInfo())
    if (f.writable) out << entry(f);
  return out.join(";;");
}

std::string formatOfFilter(const QString& selectedFilter) {
  for (const auto& f : storage::meshFormatInfo())
    if (f.writable && entry(f) == selectedFilter) return f.name;
  return {};
}

}  // namespace hexforge::gui
