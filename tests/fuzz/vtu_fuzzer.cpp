// libFuzzer target for the VTU reader, with a write/read round trip (round_trip_fuzz.hpp).
#include "hexforge/storage/vtk.hpp"
#include "round_trip_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hexforge::storage;
  return hexforge::fuzz::roundTrip("vtu", data, size, [](std::string_view t, const std::string& n) { return parseVtu(t, n); },
                                   [](const GroupedSoup& m) { return formatVtu(vtkHexMesh(m)); });
}
