#pragma once
// The particle record as VTK PolyData in memory (particleFileWrite.cpp): what particles.vtp holds,
// and the arrays that a .pvtp joining such files declares (particleSummary.h).
#include <filesystem>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "io/particleFile.h"

namespace sph::io {

// One vertex per particle, every array of data; an InputError naming file (where it would be
// written) if the arrays' sizes disagree.
vtkSmartPointer<vtkPolyData> particlePolyData(const std::filesystem::path& file,
                                              const ParticleFileData& data);

}  // namespace sph::io
