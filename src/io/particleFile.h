#pragma once
// Reading and writing particles.vtp (VTK XML PolyData, one vertex per particle; doc/design.md
// section 3.4). The file is dimension independent: vectors have three components, 2D cases live in
// the x-z plane with y = 0. Case-wide metadata travels as VTK field data so that a time
// directory is self-contained (the solver needs nothing from preProcessDict).
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/vtkMessages.h"  // captureVtkErrors(), for the readers of other VTK files

namespace sph {
class Dictionary;
}

namespace sph::io {

using Vec3 = std::array<double, 3>;

struct ParticleFileData {
  // --- field data (case metadata) ---
  int dimension = 2;              // 2 or 3
  double dx = 0;                  // particle spacing (m)
  Vec3 domainMin{}, domainMax{};  // case domain (m)
  std::array<bool, 3> periodic{};  // per axis x, y, z: leaving on one side re-enters the other
  // Open sides xMin, xMax, yMin, yMax, zMin, zMax: fluid leaving there is removed and counted.
  std::array<bool, 6> outflow{};
  double referenceDepth = 0;  // deepest water column at preProcess time (m), for c0 = coef sqrt(gH)
  double bedLevel = 0;        // z of the channel bed (m), for post-processing heights
  double time = 0;            // written as TimeValue (ParaView reads it)
  std::vector<std::string> bodyNames;  // body id -> name (index = body id)

  // --- point data, one entry per particle ---
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<double> density;
  std::vector<double> pressure;
  std::vector<double> mass;
  std::vector<std::uint8_t> kind;  // 0 fluid, 1 fixed boundary, 2 moving boundary
  std::vector<std::int32_t> body;
  std::vector<std::int64_t> id;
  // Optional (empty: absent; preProcess writes none): where each particle sits at its body's
  // zero displacement, written by sphFoam for cases with moving bodies so that a restart places
  // them exactly as the uninterrupted run (see motion/motion.h).
  std::vector<Vec3> referencePosition;
  // Optional (empty: absent): for boundary particles of walls laid out on the lattice
  // (preProcessDict `layout: lattice`), the vector from the particle to its ghost node, its
  // mirror image in the wall's face, in the body's reference pose; zero for fluid particles. The
  // mDBC boundary model reads the water there (doc/design.md section 4.5).
  std::vector<Vec3> ghostOffset;

  // --- optional field data of a decomposed case (doc/parallel.md) ---
  // Written by decomposePar in processor<N>/<time>/: the subdomain this file holds (-1: not
  // decomposed) and the boxes of all of them ({min x, y, z, max x, y, z} each, tiling the domain;
  // see parallel/subdomainBoxes.h for who owns a point).
  int subdomain = -1;
  std::vector<std::array<double, 6>> subdomainBoxes;

  std::size_t size() const { return position.size(); }
};

struct WriteOptions {
  bool binary = true;       // appended raw binary (float64 state); false: ascii
  bool compressed = false;  // zlib compression of the appended data
};

// The file format of system/controlDict: writeFormat (binary | ascii) and writeCompression.
WriteOptions readWriteOptions(const Dictionary& controlDict);

// Writes the particles to file (replacing it, through a temporary file and a rename:
// polyDataWriter.h). Particles are written in the order given; callers pass them in id order.
// Throws InputError naming the file if it cannot be written.
void writeParticles(const std::filesystem::path& file, const ParticleFileData& data,
                    const WriteOptions& options = {});

// Reads and validates a particles.vtp: it must exist and parse, carry every point array above
// (referencePosition and ghostOffset only if written) with the right number of components and tuples, finite
// values, kinds in {0,1,2}, unique ids, and the field data. Particles are returned sorted by id.
// Any problem is an InputError with one line naming the file and what is wrong ("... array
// 'density' missing", "... NaN in 'velocity' of particle id 17").
ParticleFileData readParticles(const std::filesystem::path& file);

}  // namespace sph::io
