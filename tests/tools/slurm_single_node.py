"""A single-node Slurm cluster in a temporary directory, from Debian's slurm-wlm and munge: its own munge key and
socket, its own ports, the controller and the node daemon as the current user (root here, as in CI), the node at
127.0.0.1. `env` is the environment under which sbatch, squeue and sinfo talk to it."""

import os
import shutil
import signal
import socket
import subprocess
import time

DAEMONS = ("munged", "slurmctld", "slurmd")


def missing_programs():
    return [p for p in DAEMONS + ("sbatch", "sinfo") if shutil.which(p) is None
            and not os.access(os.path.join("/usr/sbin", p), os.X_OK)]


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def program(name):
    return shutil.which(name) or os.path.join("/usr/sbin", name)


class SingleNodeSlurm:
    def __init__(self, root, cpus=2):
        self.root = root
        self.node = socket.gethostname().split(".")[0]
        for sub in ("state", "spool", "log"):
            os.makedirs(os.path.join(root, sub), exist_ok=True)
        self.conf = os.path.join(root, "slurm.conf")
        self.munge_socket = os.path.join(root, "munge.socket")
        self.env = dict(os.environ, SLURM_CONF=self.conf)
        self.cpus = cpus

    def path(self, *parts):
        return os.path.join(self.root, *parts)

    def write_config(self):
        key = self.path("munge.key")
        with open(key, "wb") as f:
            f.write(os.urandom(1024))
        os.chmod(key, 0o600)
        user = os.environ.get("USER") or subprocess.run(["id", "-un"], capture_output=True, text=True).stdout.strip()
        lines = [
            "ClusterName=csbtest",
            f"SlurmctldHost={self.node}(127.0.0.1)",
            f"SlurmUser={user}", f"SlurmdUser={user}",
            "AuthType=auth/munge", f"AuthInfo=socket={self.munge_socket}", "CredType=cred/munge",
            f"SlurmctldPort={free_port()}", f"SlurmdPort={free_port()}",
            f"StateSaveLocation={self.path('state')}", f"SlurmdSpoolDir={self.path('spool')}",
            f"SlurmctldPidFile={self.path('slurmctld.pid')}", f"SlurmdPidFile={self.path('slurmd.pid')}",
            f"SlurmctldLogFile={self.path('log', 'slurmctld.log')}", f"SlurmdLogFile={self.path('log', 'slurmd.log')}",
            # No cgroups in a container: processes tracked by their parent, no task binding.
            "ProctrackType=proctrack/linuxproc", "TaskPlugin=task/none", "MpiDefault=none",
            "SchedulerType=sched/backfill", "SelectType=select/cons_tres", "SelectTypeParameters=CR_Core",
            "ReturnToService=2", "JobAcctGatherType=jobacct_gather/none",
            "AccountingStorageType=accounting_storage/none",
            f"NodeName={self.node} NodeAddr=127.0.0.1 CPUs={self.cpus} State=UNKNOWN",
            f"PartitionName=csbtest Nodes={self.node} Default=YES MaxTime=INFINITE State=UP",
        ]
        with open(self.conf, "w") as f:
            f.write("\n".join(lines) + "\n")

    def start(self, timeout=30):
        self.write_config()
        subprocess.run([program("munged"), f"--key-file={self.path('munge.key')}", f"--socket={self.munge_socket}",
                        f"--pid-file={self.path('munged.pid')}", f"--log-file={self.path('log', 'munged.log')}",
                        f"--seed-file={self.path('munge.seed')}", "--force"], check=True, capture_output=True)
        subprocess.run([program("slurmctld"), "-c", "-f", self.conf], check=True, capture_output=True, env=self.env)
        subprocess.run([program("slurmd"), "-f", self.conf], check=True, capture_output=True, env=self.env)
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            state = subprocess.run(["sinfo", "-h", "-o", "%T"], capture_output=True, text=True, env=self.env)
            if state.returncode == 0 and state.stdout.strip() in ("idle", "mixed", "allocated"):
                return
            time.sleep(0.5)
        raise RuntimeError(f"the Slurm node did not come up within {timeout} s: " + self.logs())

    def logs(self):
        text = ""
        for name in ("munged.log", "slurmctld.log", "slurmd.log"):
            try:
                with open(self.path("log", name)) as f:
                    text += f"\n--- {name}\n" + "".join(f.readlines()[-15:])
            except OSError:
                pass
        return text

    def stop(self):
        for name in ("slurmd.pid", "slurmctld.pid", "munged.pid"):
            try:
                with open(self.path(name)) as f:
                    pid = int(f.read().strip())
            except (OSError, ValueError):
                continue
            try:
                os.kill(pid, signal.SIGTERM)
            except ProcessLookupError:
                continue
            for _ in range(50):
                try:
                    os.kill(pid, 0)
                except ProcessLookupError:
                    break
                time.sleep(0.1)
