#include "scenarios/output_dir.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace swarm3d::scenarios {

namespace fs = std::filesystem;

namespace {

// staging folders are hidden siblings: .NAME.swarm3d-PID-N
std::string StagingPrefix(const fs::path& final_dir) {
  std::string prefix = ".";  // appended, not "." + name + ...: GCC 12 warns falsely (-Wrestrict)
  prefix += final_dir.filename().string();
  prefix += ".swarm3d-";
  return prefix;
}

// a staging folder whose process is gone was left by a kill or a crash
bool OwnerIsGone(const std::string& name, const std::string& prefix) {
  const std::string rest = name.substr(prefix.size());
  const size_t dash = rest.find('-');
  if (dash == std::string::npos || dash == 0) return false;
  pid_t pid = 0;
  for (size_t i = 0; i < dash; ++i) {
    if (rest[i] < '0' || rest[i] > '9') return false;
    pid = pid * 10 + (rest[i] - '0');
  }
  if (pid == ::getpid()) return false;
  return ::kill(pid, 0) != 0 && errno == ESRCH;
}

}  // namespace

std::string DisplayDir(const fs::path& dir) {
  std::string text = dir.lexically_normal().string();
  if (!text.empty() && text.back() != '/') text += '/';
  return text;
}

bool StagedOutputDir::IsSwarm3dOutputEntry(const std::string& name) {
  static const char* const kNames[] = {"summary.json", "metrics.csv", "frames",  "run.mp4",
                                       "trials.csv",   "candidates.csv", "REPORT.md",
                                       "best.yaml",    "plots",       "metrics.png",
                                       "trials.png",   "results.json", "batch.json",     "frames.png",
                                       "batches"};
  for (const char* n : kNames) {
    if (name == n) return true;
  }
  return false;
}

StagedOutputDir::StagedOutputDir(fs::path final_dir) : final_(std::move(final_dir)) {
  if (final_.filename().empty()) final_ = final_.parent_path();  // "out/x/" names out/x
  if (final_.empty() || final_.filename() == "." || final_.filename() == "..") {
    throw std::runtime_error("output folder " + final_.string() +
                             ": name a folder of its own (it is replaced whole)");
  }
  std::error_code ec;
  if (fs::exists(final_, ec)) {
    if (!fs::is_directory(final_, ec)) {
      throw std::runtime_error("output folder " + final_.string() + " is not a folder");
    }
    for (const fs::directory_entry& e : fs::directory_iterator(final_, ec)) {
      const std::string name = e.path().filename().string();
      if (!IsSwarm3dOutputEntry(name)) {
        throw std::runtime_error("output folder " + final_.string() + " holds " + name +
                                 ", which no swarm3d run wrote; the folder is replaced whole, "
                                 "so name a new or empty one");
      }
    }
    if (ec) throw std::runtime_error("cannot read output folder " + final_.string() + ": " + ec.message());
  }
  const fs::path parent = final_.has_parent_path() ? final_.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent)) {
    throw std::runtime_error("cannot create output folder " + final_.string() + ": " +
                             (ec ? ec.message() : parent.string() + " is not a folder"));
  }
  // what killed runs left
  const std::string prefix = StagingPrefix(final_);
  for (const fs::directory_entry& e : fs::directory_iterator(parent, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && OwnerIsGone(name, prefix)) {
      std::error_code ignored;
      fs::remove_all(e.path(), ignored);
    }
  }
  static int counter = 0;
  staging_ = parent / (prefix + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec) {
    throw std::runtime_error("cannot write into output folder " + parent.string() +
                             (ec ? ": " + ec.message() : std::string()));
  }
}

StagedOutputDir::~StagedOutputDir() {
  if (committed_ || staging_.empty()) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void StagedOutputDir::Commit() {
  std::error_code ec;
  const bool replace = fs::exists(final_, ec);
  if (replace) {
    // one atomic step: staging becomes the folder, the old folder takes the staging name
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, final_.c_str(), RENAME_EXCHANGE) == 0) {
      committed_ = true;
      fs::remove_all(staging_, ec);  // the previous run's files now
      return;
    }
    if (errno != EINVAL && errno != ENOSYS && errno != EOPNOTSUPP) {
      throw std::runtime_error("cannot replace output folder " + final_.string() + ": " +
                               std::strerror(errno));
    }
    // a file system without the exchange: the old folder steps aside first (a kill in between
    // leaves it complete under its staging-style name, removed by the next run)
    const fs::path old = staging_.string() + "-old";
    fs::rename(final_, old, ec);
    if (ec) {
      throw std::runtime_error("cannot replace output folder " + final_.string() + ": " +
                               ec.message());
    }
    fs::rename(staging_, final_, ec);
    if (ec) {
      std::error_code ignored;
      fs::rename(old, final_, ignored);
      throw std::runtime_error("cannot replace output folder " + final_.string() + ": " +
                               ec.message());
    }
    committed_ = true;
    fs::remove_all(old, ec);
    return;
  }
  fs::rename(staging_, final_, ec);
  if (ec) {
    throw std::runtime_error("cannot create output folder " + final_.string() + ": " + ec.message());
  }
  committed_ = true;
}

}  // namespace swarm3d::scenarios
