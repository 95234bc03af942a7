#pragma once
// Private to storage/: what the Exodus reader and writer share.

#include <dlfcn.h>
#include <exodusII.h>

#include <array>
#include <mutex>
#include <string>

namespace hexforge::storage::detail {

// libexodusii keeps its options, its last error and the name length in globals: one
// reader or writer at a time.
inline std::mutex& exodusMutex() {
  static std::mutex m;
  return m;
}

// Exodus HEX side s (1-based) is Hexforge's local face kSideFace[s - 1]; sides 1..6 are the
// faces (1,2,6,5) (2,3,7,6) (3,4,8,7) (1,5,8,4) (1,4,3,2) (5,6,7,8) of the 1-based corners
// (Exodus element types documentation), Hexforge's f2 f3 f4 f5 f0 f1.
inline constexpr std::array<int, 6> kSideFace = {2, 3, 4, 5, 0, 1};
inline constexpr std::array<int, 6> kFaceSide = {5, 6, 1, 2, 3, 4};

// The library's last error, with NetCDF's words for the status when it has one.
inline std::string exodusError() {
  const char* message = nullptr;
  const char* function = nullptr;
  int status = 0;
  ex_get_err(&message, &function, &status);
  std::string text = message && *message ? message : "unknown Exodus error";
  if (function && *function) text = std::string(function) + ": " + text;
  // NetCDF statuses are negative and above Exodus's own message codes; positive ones below
  // 1000 are errno values, which nc_strerror words too. Exodus's 1000s say nothing more.
  // nc_strerror is looked up in the NetCDF library libexodusii loaded rather than linked:
  // Debian's libexodusii uses the MPI build of NetCDF, and linking the serial one as well
  // would put two NetCDF and two HDF5 libraries in one process.
  if ((status < 0 && status > EX_MSG) || (status > 0 && status < EX_MEMFAIL)) {
    using StrError = const char* (*)(int);
    if (const auto strError = reinterpret_cast<StrError>(::dlsym(RTLD_DEFAULT, "nc_strerror")))
      text += " (" + std::string(strError(status)) + ")";
    else
      text += " (NetCDF status " + std::to_string(status) + ")";
  }
  return text;
}

}  // namespace hexforge::storage::detail
