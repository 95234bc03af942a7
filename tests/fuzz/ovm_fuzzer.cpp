// libFuzzer target for the OpenVolumeMesh reader, with a write/read round trip (round_trip_fuzz.hpp).
#include "hexforge/storage/ovm.hpp"
#include "round_trip_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hexforge::storage;
  return hexforge::fuzz::roundTrip("ovm", data, size, [](std::string_view t, const std::string& n) { return parseOvm(t, n); },
                                   [](const GroupedSoup& m) { return formatOvm(m, "formatted.ovm"); });
}
