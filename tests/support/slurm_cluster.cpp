#include "tests/support/slurm_cluster.h"

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <random>
#include <regex>
#include <thread>

#include "io/child_process.h"
#include "tests/support/daemons.h"

namespace pbrcheck::test {
namespace {

namespace fs = std::filesystem;

std::string hostName() {
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  std::string h = host;
  return h.substr(0, h.find('.'));
}

// Waits up to `seconds` for a pid file to name a live process.
pid_t daemonPid(const fs::path& pid_file, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds * 10); ++i) {
    if (const pid_t pid = pidInFile(pid_file.string()); alive(pid)) return pid;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return 0;
}

std::string tail(const fs::path& log) {
  std::ifstream in(log);
  std::string all((std::istreambuf_iterator<char>(in)), {});
  return all.size() > 600 ? all.substr(all.size() - 600) : all;
}

// slurm.conf and gres.conf for one node, `gpus` GRES GPUs, on free ports, all state under `d`.
void writeConfig(const fs::path& d, int gpus, const std::string& socket) {
  const std::string host = hostName();
  std::ofstream conf(d / "slurm.conf");
  conf << "ClusterName=pbrcheck\nSlurmctldHost=" << host << "(127.0.0.1)\n"
       << "SlurmctldPort=" << freePort() << "\nSlurmdPort=" << freePort() << "\n"
       << "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" << socket << "\n"
       << "SlurmUser=root\nSlurmdUser=root\nStateSaveLocation=" << (d / "state").string() << "\n"
       << "SlurmdSpoolDir=" << (d / "spool").string() << "\n"
       << "SlurmctldPidFile=" << (d / "slurmctld.pid").string() << "\n"
       << "SlurmdPidFile=" << (d / "slurmd.pid").string() << "\n"
       << "SlurmctldLogFile=" << (d / "slurmctld.log").string() << "\n"
       << "SlurmdLogFile=" << (d / "slurmd.log").string() << "\n"
       << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
       << "SchedulerType=sched/builtin\nSelectType=select/cons_tres\n"
       << "SelectTypeParameters=CR_Core\nReturnToService=2\nMpiDefault=none\n"
       << "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
       << "JobCompType=jobcomp/none\nJobRequeue=1\nGresTypes=gpu\n"
       << "NodeName=" << host
       << " NodeAddr=127.0.0.1 CPUs=" << std::max(1u, std::thread::hardware_concurrency())
       << " Gres=gpu:" << gpus << " State=UNKNOWN\n"
       << "PartitionName=fleet Nodes=" << host
       << " Default=YES MaxTime=INFINITE State=UP OverSubscribe=YES\n";
  conf.close();
  std::ofstream gres(d / "gres.conf");
  const char* devices[] = {"/dev/null", "/dev/zero", "/dev/full", "/dev/random", "/dev/urandom"};
  for (int g = 0; g < gpus && g < 5; ++g)
    gres << "NodeName=" << host << " Name=gpu File=" << devices[g] << "\n";
  gres.close();
}

}  // namespace

std::unique_ptr<SlurmCluster> SlurmCluster::start(int gpus, std::string& why_not) {
  for (const char* tool : {"/usr/sbin/munged", "/usr/sbin/slurmctld", "/usr/sbin/slurmd"})
    if (!fs::exists(tool)) {
      why_not = std::string("no ") + tool + " (apt install slurm-wlm munge; ./setup.sh does)";
      return nullptr;
    }
  if (::geteuid() != 0) {
    why_not = "slurmd must run as root to start jobs, and this test runs as user " +
              std::to_string(::geteuid()) + " (CI runs it as root)";
    return nullptr;
  }
  std::unique_ptr<SlurmCluster> c(new SlurmCluster);
  char tmpl[] = "/tmp/pbrcheck-slurm-XXXXXX";
  if (!::mkdtemp(tmpl)) {
    why_not = "cannot make a temporary folder";
    return nullptr;
  }
  c->root_ = tmpl;
  const fs::path& d = c->root_;
  fs::create_directories(d / "munge");
  fs::create_directories(d / "state");
  fs::create_directories(d / "spool");
  ::chmod((d / "munge").c_str(), 0700);
  {
    std::mt19937_64 rng(std::random_device{}());
    std::ofstream key(d / "munge" / "munge.key", std::ios::binary);
    for (int i = 0; i < 128; ++i) {
      const uint64_t word = rng();
      key.write(reinterpret_cast<const char*>(&word), sizeof word);
    }
  }
  ::chmod((d / "munge" / "munge.key").c_str(), 0400);
  const std::string socket = (d / "munge" / "munge.socket").string();
  runCapturingOutput({"/usr/sbin/munged", "--force",
                      "--key-file=" + (d / "munge/munge.key").string(), "--socket=" + socket,
                      "--log-file=" + (d / "munge/munged.log").string(),
                      "--pid-file=" + (d / "munge/munged.pid").string(),
                      "--seed-file=" + (d / "munge/munged.seed").string()});
  c->munged_ = daemonPid(d / "munge" / "munged.pid", 10);
  if (!c->munged_) {
    why_not = "munged did not start: " + tail(d / "munge" / "munged.log");
    return nullptr;
  }
  writeConfig(d, gpus, socket);
  ::setenv("SLURM_CONF", (d / "slurm.conf").c_str(), 1);
  runCapturingOutput({"/usr/sbin/slurmctld", "-i"});
  c->slurmctld_ = daemonPid(d / "slurmctld.pid", 20);
  if (!c->slurmctld_) {
    why_not = "slurmctld did not start: " + tail(d / "slurmctld.log");
    return nullptr;
  }
  runCapturingOutput({"/usr/sbin/slurmd"});
  c->slurmd_ = daemonPid(d / "slurmd.pid", 20);
  if (!c->slurmd_) {
    why_not = "slurmd did not start: " + tail(d / "slurmd.log");
    return nullptr;
  }
  for (int i = 0; i < 300; ++i) {  // the node registers: sinfo says idle
    const ChildOutcome s = runCapturingOutput({"sinfo", "-h", "-o", "%T"});
    if (s.output.find("idle") != std::string::npos) return c;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  why_not = "the node did not come up: " + tail(d / "slurmd.log");
  return nullptr;
}

std::string SlurmCluster::waitForJob(const std::string& job_id, double seconds) const {
  static const std::regex state(R"(JobState=([A-Z_]+))");
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  std::string last;
  while (std::chrono::steady_clock::now() < until) {
    const ChildOutcome s = runCapturingOutput({"scontrol", "show", "job", job_id});
    std::smatch m;
    last = std::regex_search(s.output, m, state) ? m[1].str() : "";
    if (!last.empty() && last != "PENDING" && last != "RUNNING" && last != "CONFIGURING" &&
        last != "COMPLETING")
      return last;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  return last;
}

SlurmCluster::~SlurmCluster() {
  if (slurmctld_) {
    runCapturingOutput({"scancel", "--partition=fleet"});
    for (int i = 0; i < 100; ++i) {  // the jobs' steps end before their slurmd goes
      const ChildOutcome q = runCapturingOutput({"squeue", "-h"});
      if (q.output.empty()) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  stopByPid(slurmd_);
  stopByPid(slurmctld_);
  stopByPid(munged_);
  ::unsetenv("SLURM_CONF");
  std::error_code ec;
  if (!root_.empty()) fs::remove_all(root_, ec);
}

}  // namespace pbrcheck::test
