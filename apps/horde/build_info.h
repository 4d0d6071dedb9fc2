// What built this program, for run records (meta.json).
#pragma once

namespace horde {

const char* build_commit();  // git commit of the source tree at build time ("unknown" outside git)
bool build_dirty();          // the tree had uncommitted changes to tracked files
inline const char* build_compiler() { return "g++ " __VERSION__; }
inline const char* build_type() { return HORDE_BUILD_TYPE; }  // Release, Debug, ...
inline const char* build_version() { return HORDE_VERSION; }  // the project's version (CMakeLists.txt)

}  // namespace horde
