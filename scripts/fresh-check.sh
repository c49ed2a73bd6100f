#!/usr/bin/env bash
# Run the README's two commands as a new user would, on a bare Debian 12 machine:
# build a minbase bookworm root with mmdebstrap, clone this checkout's HEAD into it
# and run scripts/demo.sh and scripts/test.sh there as root (chroot, /proc /sys /dev
# bound, a private tmpfs on /tmp and /dev/shm). Prints each script's verdict and time;
# exits non-zero if either fails. Not part of CI: run it before resolving an issue
# that adds a dependency. Needs root and the network; only committed work is tested.
#
# Usage: scripts/fresh-check.sh [--demo-only] [--keep] [--root DIR] [--reuse DIR]
#   --demo-only  run scripts/demo.sh only
#   --keep       keep the root afterwards (unmounted) for debugging
#   --root DIR   build the root in DIR (new or empty; default: a new /var/tmp/lib3dsc-fresh.*)
#   --reuse DIR  run again in a root kept earlier: the clone moves to the current HEAD,
#                the packages installed before stay (so this proves nothing about deps.sh)
# Mirrors: FRESH_MIRROR (default http://deb.debian.org/debian, suites bookworm and
# bookworm-updates) and FRESH_SECURITY_MIRROR (default http://deb.debian.org/debian-security).
set -euo pipefail
{ # read whole before it runs: editing the file during a long run must not change this run

demo_only=0 keep=0 root="" reuse=0
while [ $# -gt 0 ]; do
  case "$1" in
    --demo-only) demo_only=1 ;;
    --keep) keep=1 ;;
    --root) root=${2:?--root needs a directory}; shift ;;
    --reuse) root=${2:?--reuse needs a directory}; reuse=1 keep=1; shift ;;
    -h|--help) sed -n '2,/^set -euo/{/^set -euo/d;s/^# \{0,1\}//;p}' "$0"; exit 0 ;;
    *) echo "fresh-check: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
  shift
done

[ "$(id -u)" -eq 0 ] || { echo "fresh-check: run as root (mmdebstrap, mount, chroot)" >&2; exit 2; }
src=$(cd "$(dirname "$0")/.." && git rev-parse --show-toplevel)
head=$(git -C "$src" rev-parse HEAD)
git -C "$src" diff --quiet HEAD -- || echo "fresh-check: uncommitted changes are not tested (HEAD is $head)"
[ $reuse -eq 1 ] || "$src/scripts/deps.sh" fresh

mirror=${FRESH_MIRROR:-http://deb.debian.org/debian}
security=${FRESH_SECURITY_MIRROR:-http://deb.debian.org/debian-security}
if [ -z "$root" ]; then
  root=$(mktemp -d /var/tmp/lib3dsc-fresh.XXXXXX)
elif [ $reuse -eq 0 ]; then
  mkdir -p "$root"
  [ -z "$(ls -A "$root")" ] || { echo "fresh-check: $root is not empty" >&2; exit 2; }
fi
root=$(cd "$root" && pwd -P)
[ "$root" != / ] || { echo "fresh-check: refusing / as the root" >&2; exit 2; }

mounts=()   # mount points made here, unmounted in reverse order
chroot_pids() {
  local p
  for p in /proc/[0-9]*; do
    [ "$(readlink "$p/root" 2>/dev/null)" = "$root" ] && echo "${p#/proc/}"
  done
  return 0
}
cleanup() {
  local status=$? i pids
  trap - EXIT INT TERM
  # Whatever still runs in the root (an Xvfb after Ctrl-C, say) keeps its mounts busy.
  pids=$(chroot_pids)
  if [ -n "$pids" ]; then
    # shellcheck disable=SC2086
    kill $pids 2>/dev/null || true
    sleep 2
    pids=$(chroot_pids)
    # shellcheck disable=SC2086
    [ -z "$pids" ] || kill -KILL $pids 2>/dev/null || true
  fi
  for ((i = ${#mounts[@]} - 1; i >= 0; i--)); do
    umount -R "${mounts[i]}" 2>/dev/null || umount -R -l "${mounts[i]}" || true
  done
  if findmnt -rn -o TARGET | grep -q "^$root/"; then
    echo "fresh-check: mounts remain under $root; not removing it" >&2
    findmnt -rn -o TARGET | grep "^$root/" >&2
    status=1
  elif [ $keep -eq 1 ]; then
    echo "fresh-check: root kept in $root (run again there with --reuse $root)"
  else
    rm -rf --one-file-system "$root"
  fi
  exit $status
}
trap cleanup EXIT
trap 'echo "fresh-check: interrupted" >&2; exit 130' INT TERM

elapsed() { local s=$(($(date +%s) - $1)); printf '%dm%02ds' $((s / 60)) $((s % 60)); }
started=$(date +%s)

if [ $reuse -eq 0 ]; then
  printf '==== fresh-check: mmdebstrap --variant=minbase bookworm into %s\n' "$root"
  t0=$(date +%s)
  mmdebstrap --variant=minbase bookworm "$root" \
    "deb $mirror bookworm main" "deb $mirror bookworm-updates main" "deb $security bookworm-security main"
  printf '==== fresh-check: root built in %s (%s)\n' "$(elapsed "$t0")" "$(du -sh "$root" | cut -f1)"
  git clone -q --no-hardlinks "$src" "$root/lib3dsc"
fi
git -C "$root/lib3dsc" fetch -q "$src" "$head" 2>/dev/null || git -C "$root/lib3dsc" fetch -q "$src"
git -C "$root/lib3dsc" checkout -q --detach "$head"
echo "==== fresh-check: /lib3dsc at $(git -C "$root/lib3dsc" log -1 --format='%h %s')"
cp -L /etc/resolv.conf "$root/etc/resolv.conf"
# The machine's own way out, not the project's: the CA certificates it trusts (this
# workplace reaches the package registries through its own CA) and pip's settings.
# Kept where update-ca-certificates finds them again when a package reinstalls the bundle.
if [ -d /usr/local/share/ca-certificates ]; then
  mkdir -p "$root/usr/local/share/ca-certificates"
  cp -L /usr/local/share/ca-certificates/* "$root/usr/local/share/ca-certificates/" 2>/dev/null || true
fi
if [ -f /etc/ssl/certs/ca-certificates.crt ]; then
  mkdir -p "$root/etc/ssl/certs"
  cp -L /etc/ssl/certs/ca-certificates.crt "$root/etc/ssl/certs/ca-certificates.crt"
fi
[ -f /etc/pip.conf ] && cp -L /etc/pip.conf "$root/etc/pip.conf"

for m in proc sys dev; do
  mount --rbind "/$m" "$root/$m"
  mount --make-rslave "$root/$m"
  mounts+=("$root/$m")
done
# Never the host's /tmp or /dev/shm: lock files, sockets and build output stay in the root.
# The network namespace (abstract X sockets) is shared: the tests' Xvfb picks a display
# free here and on the host alike, and admits only its own cookie (with_xvfb.py).
mount -t tmpfs -o mode=1777,nosuid,nodev tmpfs "$root/tmp"
mounts+=("$root/tmp")
mount -t tmpfs -o mode=1777,nosuid,nodev tmpfs "$root/dev/shm"

verdicts=() failed=0
run_in_root() {   # run_in_root SCRIPT: run scripts/SCRIPT in the root, record its verdict and time
  local t0 verdict
  printf '\n==== fresh-check: %s\n' "$1"
  t0=$(date +%s)
  # A login shell's environment, nothing of ours (no DISPLAY, XAUTHORITY, CC, ...).
  if chroot "$root" /usr/bin/env -i HOME=/root TERM="${TERM:-dumb}" \
       PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
       /bin/bash -c 'cd /lib3dsc && scripts/'"$1"; then
    verdict=PASS
  else
    verdict="FAIL (exit $?)"
    failed=1
  fi
  verdicts+=("$(printf '%-8s %s in %s' "$1" "$verdict" "$(elapsed "$t0")")")
  printf '==== fresh-check: %s\n' "${verdicts[-1]}"
}
run_in_root demo.sh
[ $demo_only -eq 1 ] || run_in_root test.sh

printf '\n==== fresh-check verdict (%s, bookworm minbase):\n' "$(git -C "$src" log -1 --format=%h "$head")"
printf '  %s\n' "${verdicts[@]}"
printf '  (%s in all, the root included)\n' "$(elapsed "$started")"
exit $failed
}
