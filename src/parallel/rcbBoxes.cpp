#include "parallel/rcbBoxes.h"

#include <zoltan.h>

#include <algorithm>
#include <cfloat>
#include <string>

#include <fmt/format.h>

#include "core/errors.h"

namespace sph::parallel {

namespace {

// What Zoltan's query functions read: this rank's points.
struct Points {
  const std::vector<io::Vec3>& position;
  const std::vector<double>& weight;
  unsigned rank;
};

int count(void* data, int* error) {
  *error = ZOLTAN_OK;
  return static_cast<int>(static_cast<const Points*>(data)->position.size());
}

// A point's global id is (rank, index): unique whatever ZOLTAN_ID_TYPE's width.
void list(void* data, int, int, ZOLTAN_ID_PTR global, ZOLTAN_ID_PTR local, int weightDim,
          float* weight, int* error) {
  const auto& p = *static_cast<const Points*>(data);
  for (std::size_t i = 0; i < p.position.size(); ++i) {
    global[2 * i] = p.rank;
    global[2 * i + 1] = static_cast<ZOLTAN_ID_TYPE>(i);
    local[i] = static_cast<ZOLTAN_ID_TYPE>(i);
    if (weightDim == 1) weight[i] = static_cast<float>(p.weight[i]);
  }
  *error = ZOLTAN_OK;
}

int dimensions(void*, int* error) {
  *error = ZOLTAN_OK;
  return 3;
}

void coordinates(void* data, int, int, int n, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR local, int, double* x,
                 int* error) {
  const auto& p = *static_cast<const Points*>(data);
  for (int k = 0; k < n; ++k)
    for (int a = 0; a < 3; ++a) x[3 * k + a] = p.position[local[k]][static_cast<std::size_t>(a)];
  *error = ZOLTAN_OK;
}

void check(int code, const char* what) {
  if (code != ZOLTAN_OK && code != ZOLTAN_WARN)
    throw InputError(fmt::format("Zoltan ({}) failed with code {}", what, code));
}

}  // namespace

SubdomainBoxes rcbBoxes(const Communicator& world, const std::vector<io::Vec3>& position,
                        const std::vector<double>& weight, int parts, const io::Vec3& outerMin,
                        const io::Vec3& outerMax, double imbalanceTolerance) {
  if (parts == 1)  // Zoltan's box of a single part is empty, not the whole domain
    return SubdomainBoxes({Box{outerMin[0], outerMin[1], outerMin[2], outerMax[0], outerMax[1], outerMax[2]}});
  static const bool initialised = [] {
    float version = 0.0f;
    return Zoltan_Initialize(0, nullptr, &version) == ZOLTAN_OK;
  }();
  if (!initialised) throw InputError("Zoltan could not be initialised");
  Points points{position, weight, static_cast<unsigned>(world.rank())};
  Zoltan_Struct* zz = Zoltan_Create(MPI_COMM_WORLD);
  const auto set = [&](const char* key, const std::string& value) {
    check(Zoltan_Set_Param(zz, key, value.c_str()), key);
  };
  set("DEBUG_LEVEL", "0");
  set("LB_METHOD", "RCB");
  set("KEEP_CUTS", "1");  // for Zoltan_RCB_Box
  // A cut halfway between the nearest points on either side, not on one: owner() puts a point
  // on a cut above it, so a cut on a lattice plane would move that whole plane.
  set("AVERAGE_CUTS", "1");
  set("RETURN_LISTS", "NONE");  // the boxes are all we use: owner() assigns the particles
  set("NUM_GID_ENTRIES", "2");
  set("NUM_LID_ENTRIES", "1");
  set("OBJ_WEIGHT_DIM", "1");
  set("NUM_GLOBAL_PARTS", std::to_string(parts));
  set("IMBALANCE_TOL", fmt::format("{}", imbalanceTolerance));
  Zoltan_Set_Num_Obj_Fn(zz, count, &points);
  Zoltan_Set_Obj_List_Fn(zz, list, &points);
  Zoltan_Set_Num_Geom_Fn(zz, dimensions, &points);
  Zoltan_Set_Geom_Multi_Fn(zz, coordinates, &points);
  int changes = 0, gidEntries = 0, lidEntries = 0, imports = 0, exports = 0;
  ZOLTAN_ID_PTR importGlobal = nullptr, importLocal = nullptr, exportGlobal = nullptr, exportLocal = nullptr;
  int *importProcs = nullptr, *importParts = nullptr, *exportProcs = nullptr, *exportParts = nullptr;
  const int code = Zoltan_LB_Partition(zz, &changes, &gidEntries, &lidEntries, &imports, &importGlobal,
                                       &importLocal, &importProcs, &importParts, &exports,
                                       &exportGlobal, &exportLocal, &exportProcs, &exportParts);
  Zoltan_LB_Free_Part(&importGlobal, &importLocal, &importProcs, &importParts);
  Zoltan_LB_Free_Part(&exportGlobal, &exportLocal, &exportProcs, &exportParts);
  std::vector<Box> boxes(static_cast<std::size_t>(parts));
  int boxCode = code;
  for (int p = 0; p < parts && (boxCode == ZOLTAN_OK || boxCode == ZOLTAN_WARN); ++p) {
    Box& b = boxes[static_cast<std::size_t>(p)];
    int ndim = 0;
    boxCode = Zoltan_RCB_Box(zz, p, &ndim, &b[0], &b[1], &b[2], &b[3], &b[4], &b[5]);
    // Zoltan leaves the outer sides at +-DBL_MAX; a cut beyond the bounds (a point outside
    // the domain) is clamped to them, which keeps the tiling (owner() unbounds the outer sides).
    for (int a = 0; a < 3; ++a) {
      b[a] = std::clamp(b[a], outerMin[a], outerMax[a]);
      b[a + 3] = std::clamp(b[a + 3], outerMin[a], outerMax[a]);
    }
  }
  Zoltan_Destroy(&zz);
  check(code, "LB_Partition");
  check(boxCode, "RCB_Box");
  return SubdomainBoxes(std::move(boxes));
}

}  // namespace sph::parallel
