#pragma once
// `animconv farm submit`: the stages before the render run here (well under a second a
// scene), then each scene becomes one Slurm job array of render chunks and one mux job that
// depends on every task of its own array (afterok:J_0:J_1:..., not afterok:J, which stays
// failed after a retried task succeeds). Several scenes make a batch; each mux waits only for
// its own chunks. Nothing is submitted unless every scene is valid and Slurm answers.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "farm/chunks.h"
#include "farm/farm_run.h"

namespace animconv::farm {

struct SubmitRequest {
  std::vector<std::filesystem::path> scenes;
  std::filesystem::path outDir;          // one scene: its run folder; several: DIR/<scene>/
  Chunking chunking;
  std::optional<std::pair<int64_t, int64_t>> frames;
  std::optional<std::pair<int, int>> resolution;
  std::optional<int> spp;
  bool preview = false;
  std::string partition;
  std::vector<std::string> sbatchArgs;   // the site's own options, passed to every sbatch
  int retries = 2;
  // Tasks of a scene's plates array at most (the chunks, and kPlateTasksPerPlate, cap it too); 0: no
  // plates array, the render tasks trace their own shots' plates; -1: plateTasksFor the
  // partition.
  int plateTasks = -1;
  bool quiet = false;
  std::filesystem::path animconv;        // the program the jobs run (this one)
  std::string firstFarmStage = "render"; // the stage the tasks run; `run --stop-before` it prepares
};

// A plates array has at most this many tasks per still plate: each traces a band of a plate
// or more (render/plate_pass.h); past it a task's own start and scene (about 0.7 s at
// 1280x720) would outweigh its band.
inline constexpr int64_t kPlateTasksPerPlate = 4;

// How many plates tasks a scene's array may have at most when the submit names no bound,
// from the partition's nodes that respond now (Slurm::respondingNodes): one each, none when
// one node responds, one when that is not known (farm/submit.cpp, docs/farm.md).
int plateTasksFor(std::optional<int> respondingNodes);

// Submits the batch and returns each scene's record (also written as <run>/farm.json).
// Throws InputError for a bad scene or option, Error when Slurm is missing, does not answer
// or refuses; in every case nothing stays submitted.
std::vector<FarmRun> submitBatch(const SubmitRequest& request);

}  // namespace animconv::farm
