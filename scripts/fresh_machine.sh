#!/usr/bin/env bash
# Runs a command of the README the way a newcomer does: on a pristine Debian 12 (debootstrap
# minbase: no compiler, no cmake, no library), with a clean clone of this checkout's HEAD copied
# in and nothing else installed; exits with the command's exit code.
#   scripts/fresh_machine.sh COMMAND [ARGS...]     e.g. scripts/fresh_machine.sh scripts/run.sh --plant analytic
# Needs root. The pristine base is made once and kept outside the clone, in
# $BLOCKSIM_FRESH_CACHE (default /var/cache/blocksim/bookworm-minbase); every run works on a
# copy of it, removed afterwards. The command's output goes to stdout/stderr as it runs.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
[ $# -gt 0 ] || { echo "usage: scripts/fresh_machine.sh COMMAND [ARGS...]" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || { echo "error: scripts/fresh_machine.sh needs root (debootstrap, chroot)" >&2; exit 2; }
for tool in debootstrap git; do
  command -v "$tool" >/dev/null || { echo "error: $tool is not installed (apt-get install $tool)" >&2; exit 2; }
done
base=${BLOCKSIM_FRESH_CACHE:-/var/cache/blocksim/bookworm-minbase}

if [ ! -x "$base/usr/bin/apt-get" ]; then
  # The mirror this machine's apt already uses: the only one it can reach.
  mirror=$(grep -rhoE '^deb(\s+\[[^]]*\])?\s+\S+' /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null |
           awk '{print $NF}' | head -n 1 || true)
  [ -n "$mirror" ] || mirror=$(grep -rhoE '^URIs:\s*\S+' /etc/apt/sources.list.d/*.sources 2>/dev/null |
                               awk '{print $2}' | head -n 1 || true)
  [ -n "$mirror" ] || { echo "error: no Debian mirror found in /etc/apt/sources.list*" >&2; exit 1; }
  echo "fresh: making the pristine Debian 12 base in $base (once per machine) from $mirror" >&2
  start=$SECONDS
  mkdir -p "$(dirname "$base")"
  partial="$base.partial"
  rm -rf "$partial"
  debootstrap --variant=minbase bookworm "$partial" "$mirror" >"$partial.log" 2>&1 ||
    { echo "error: debootstrap failed: $(tail -n 3 "$partial.log")" >&2; exit 1; }
  rm -f "$partial.log"
  mv "$partial" "$base"  # only a complete base is ever used
  echo "fresh: base made in $((SECONDS - start)) s" >&2
fi

root=$(mktemp -d /var/tmp/blocksim-fresh.XXXXXX)
cleanup() {
  umount "$root/proc" "$root/dev" 2>/dev/null || true
  rm -rf --one-file-system "$root"
}
trap cleanup EXIT
cp -a "$base/." "$root/"
cp /etc/resolv.conf "$root/etc/resolv.conf" 2>/dev/null || true
git clone -q . "$root/root/blocksim"
mount --bind /proc "$root/proc"
mount --bind /dev "$root/dev"
printf -v command ' %q' "$@"
echo "fresh: running${command} in a clean clone of $(git rev-parse --short HEAD) on pristine Debian 12" >&2
start=$SECONDS
rc=0
chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
  bash -c "cd /root/blocksim &&${command}" || rc=$?
echo "fresh:${command}: exit $rc in $((SECONDS - start)) s" >&2
exit "$rc"
