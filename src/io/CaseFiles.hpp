#pragma once
// Reading and writing the time folders of a case (VTK XML, ParaView-ready) and the
// case's .pvd collection. Only io/ sees VTK.
//
// Layout: <case>/<timeName>/pfem.vtu, one VTK XML unstructured grid with
//   points      all nodes (particles and wall nodes), Float64, z = 0
//   cells       the current mesh triangles, then the wall segments as lines
//   point data  nodeId (Int64), U (3 components, z = 0), p, h, material (Int32, -1 on
//               walls), patch (Int32, -1 on particles), wall, freeSurface, isolated,
//               interface (UInt8, 0/1), elasticStress (3 components) when present
//   field data  time, timeIndex, materialNames, patchNames, and each solverState entry
// Binary appended, zlib-compressed, UInt64 headers. The .pvd lists the time folders that
// hold a pfem.vtu, in numerical order, with paths relative to the case.
#include <filesystem>
#include <string>

#include "core/CaseState.hpp"

namespace pfem {

inline constexpr const char* timeFolderFileName = "pfem.vtu";

// Writes <case>/<timeName>/pfem.vtu atomically: the folder is written as a hidden
// temporary beside the target and renamed into place, so a killed run never leaves a
// half-written time folder. An existing target folder is replaced only if `overwrite`;
// otherwise std::runtime_error. Returns the folder written.
std::filesystem::path writeTimeFolder(const std::filesystem::path& caseDir,
                                      const std::string& timeName, const CaseState& state,
                                      bool overwrite);

// Reads a time folder back: exactly what was written (doubles bit for bit).
// InputError if the folder or its pfem.vtu is missing or unreadable.
CaseState readTimeFolder(const std::filesystem::path& timeFolder);

// Rewrites <case>/<caseName>.pvd (atomically) listing the time folders present.
// caseName is the case folder's name. Returns the path of the .pvd.
std::filesystem::path writePvd(const std::filesystem::path& caseDir);

}  // namespace pfem
