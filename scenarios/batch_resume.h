// What lets an interrupted batch continue: the folder's batch.json manifest (the batch asked
// for, and how far it got) and its trials.csv read back into trial records, so that
// `swarm3d batch --resume` runs only the missing trials and writes the same bytes an
// uninterrupted batch would.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "scenarios/batch.h"

namespace swarm3d::scenarios {

/// batch.json: the batch a folder holds.
struct BatchManifest {
  std::string scenario;       ///< the FILE the batch was started with
  std::string scenario_hash;  ///< FNV-1a 64 of its bytes, hex: a changed file cannot be resumed
  std::vector<std::string> sets;
  std::vector<std::string> variants;  ///< the --vary labels, in order
  uint64_t trials = 0;                ///< per variant
  uint64_t trials_done = 0;           ///< over all variants
  bool complete = false;
};

/// The manifest of a batch run from spec on a scenario file with that hash.
BatchManifest ManifestOf(const BatchSpec& spec, const std::string& scenario_hash,
                         const BatchResult& result);
std::string BatchManifestJson(const BatchManifest& manifest);
/// FNV-1a 64 of the file's bytes, as 16 hex digits; throws std::runtime_error when unreadable.
std::string ScenarioFileHash(const std::string& path);

/// What --resume found in a batch folder.
struct ResumeState {
  BatchManifest manifest;
  std::vector<TrialRecord> done;  ///< the trials of trials.csv
};

/// Reads dir/batch.json and dir/trials.csv for a batch about to run as spec on a file of that
/// hash. Throws std::runtime_error naming the file and the reason when either is missing or
/// unreadable, or when the folder holds another batch (file, --set, --vary or --trials differ).
ResumeState ReadResumableBatch(const std::filesystem::path& dir, const BatchSpec& spec,
                               const std::string& scenario_hash);

/// Writes a batch folder as a unit (staged, swapped in whole): trials.csv, summary.json and
/// batch.json of the trials done (all of them once complete), and trials.png when asked.
void WriteBatchFolder(const std::filesystem::path& dir, const BatchResult& result,
                      const BatchManifest& manifest, bool plot);

/// A batch run in a folder it can be resumed from. With resume, the batch folder at dir must
/// hold this batch (ReadResumableBatch; it throws otherwise): its trials are kept and only the
/// missing ones run; on_resume (may be empty) hears their count before they do. The folder is rewritten whole with
/// the trials done at every checkpoint and at the end, complete or not (spec.interrupt stops
/// the batch), trials.png too when plot and complete.
BatchResult RunBatchInFolder(BatchSpec spec, const std::filesystem::path& dir, bool resume,
                             bool plot = false,
                             const std::function<void(size_t kept)>& on_resume = {});

}  // namespace swarm3d::scenarios
