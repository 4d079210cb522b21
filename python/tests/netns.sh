#!/bin/sh
# netns.sh COMMAND [ARGS...]: run COMMAND in a private network namespace whose only interface is
# loopback (brought up here), and in a private PID namespace so that every process it starts
# (Ray's GCS server, raylet, workers) is killed when COMMAND's shell exits: nothing can reach the
# machine's network, and nothing is left behind. Needs root (or CAP_SYS_ADMIN), unshare(1) from
# util-linux and ip(8) from iproute2. Exits with COMMAND's status.
set -e
if [ "$#" -eq 0 ]; then
    echo "usage: netns.sh COMMAND [ARGS...]" >&2
    exit 2
fi
# sh stays PID 1 of the new namespace (no exec), so it reaps orphans; when it exits the kernel
# kills what is left in the namespace.
exec unshare --net --pid --fork --mount-proc sh -c 'ip link set lo up && "$@"' netns "$@"
