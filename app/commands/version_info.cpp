// adlayer --version: the version, the git commit and build type (set at configure time,
// app/CMakeLists.txt) and the versions of the libraries it was built with, from their headers
// and, where they have one, their run-time API.
#include <CLI/Version.hpp>
#include <GL/osmesa.h>
#include <H5public.h>
#include <imgui.h>

#include <cstdio>
#include <lua.hpp>
#include <string>

#include "app/commands/commands.hpp"

#ifndef ADL_GIT_COMMIT
#define ADL_GIT_COMMIT "unknown"
#endif
#ifndef ADL_BUILD_TYPE
#define ADL_BUILD_TYPE "unknown"
#endif
#ifndef ADL_MESA_VERSION
#define ADL_MESA_VERSION "unknown"
#endif

namespace adl::app {

std::string version_text() {
  unsigned h5_major = 0, h5_minor = 0, h5_release = 0;
  H5get_libversion(&h5_major, &h5_minor, &h5_release);
  char buf[768];
  std::snprintf(buf, sizeof buf,
                "adlayer %s\n"
                "  git commit  %s\n"
                "  build type  %s\n"
                "  HDF5        %u.%u.%u (headers %d.%d.%d)\n"
                "  Lua         %s\n"
                "  Dear ImGui  %s\n"
                "  OSMesa      API %d.%d (pkg-config osmesa %s)\n"
                "  CLI11       %s\n",
                ADL_VERSION, ADL_GIT_COMMIT, ADL_BUILD_TYPE, h5_major, h5_minor, h5_release,
                H5_VERS_MAJOR, H5_VERS_MINOR, H5_VERS_RELEASE, LUA_RELEASE, ImGui::GetVersion(),
                OSMESA_MAJOR_VERSION, OSMESA_MINOR_VERSION, ADL_MESA_VERSION, CLI11_VERSION);
  return buf;
}

}  // namespace adl::app
