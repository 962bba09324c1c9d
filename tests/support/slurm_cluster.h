// A real single-node Slurm cluster for a test (Debian's slurm-wlm and munge): munged with its own
// key, slurmctld and slurmd with a minimal slurm.conf in a temporary folder, on free local ports,
// the node offering `gpus` GPUs through GRES (device files /dev/null, /dev/zero, ...: stand-ins;
// Slurm hands a task its index in SLURM_JOB_GPUS). SLURM_CONF is set for this process and its
// children (sbatch, squeue, scontrol). Root only (slurmd starts jobs as their users). The
// destructor cancels the cluster's jobs, stops the three daemons by pid and removes the folder.
// Where it cannot start, start() says why: the test skips with that reason.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <memory>
#include <string>

namespace pbrcheck::test {

class SlurmCluster {
 public:
  static std::unique_ptr<SlurmCluster> start(int gpus, std::string& why_not);
  ~SlurmCluster();
  SlurmCluster(const SlurmCluster&) = delete;
  SlurmCluster& operator=(const SlurmCluster&) = delete;

  // `scontrol show job ID`'s JobState (PENDING, RUNNING, COMPLETED, FAILED, ...), once it is not
  // PENDING or RUNNING or `seconds` have passed; "" for an unknown job.
  std::string waitForJob(const std::string& job_id, double seconds) const;
  const std::filesystem::path& folder() const { return root_; }

 private:
  SlurmCluster() = default;
  std::filesystem::path root_;
  pid_t munged_ = 0, slurmctld_ = 0, slurmd_ = 0;
};

}  // namespace pbrcheck::test
