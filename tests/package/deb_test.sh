#!/usr/bin/env bash
# The Debian package for lab machines (cmake/RoadrigPackage.cmake, CPack), tried as a lab would:
#   extract  cpack builds roadrig_VERSION_ARCH.deb from the build tree; its control declares the
#            libraries the binary needs (Fast DDS, spdlog, SUNDIALS, yaml-cpp, ...); its files
#            are under /usr (binary, QoS files, scenarios and vehicles, docs, systemd template
#            units, the example run file); the units pass `systemd-analyze verify` (when there);
#            the extracted binary, started from an unrelated directory, runs a scenario of its
#            /usr/share/roadrig and writes the trace of the build tree's binary, byte for byte.
#   clean    (only with ROADRIG_CLEAN_ROOT=1: minutes and a Debian mirror) the same package
#            installed with apt-get into a fresh Debian 12 made by debootstrap, which pulls Fast
#            DDS and the rest; `roadrig run /usr/share/roadrig/scenarios/paper/step.yaml` there
#            gives the same trace. Exit 77 (skipped) without it.
# Usage: deb_test.sh BUILD_DIR WORK_DIR extract|clean
set -euo pipefail
BUILD="$1" WORK="$2" MODE="$3"
fail() { echo "FAIL: $*" >&2; exit 1; }
if [ "$MODE" = clean ] && [ "${ROADRIG_CLEAN_ROOT:-0}" != 1 ]; then
  echo "SKIPPED: set ROADRIG_CLEAN_ROOT=1 to install the package into a debootstrap root"
  exit 77
fi
rm -rf "$WORK"
mkdir -p "$WORK"
cpack -G DEB --config "$BUILD/CPackConfig.cmake" -B "$WORK/cpack" > "$WORK/cpack.log" 2>&1 \
  || fail "cpack: $(tail -n 10 "$WORK/cpack.log")"
deb=$(ls "$WORK"/cpack/roadrig_*.deb)
echo "built $(basename "$deb"), $(stat -c %s "$deb") bytes"
"$BUILD/bin/roadrig" run "$BUILD/share/roadrig/scenarios/paper/step.yaml" --out "$WORK/ref" --quiet > /dev/null

if [ "$MODE" = extract ]; then
  depends=$(dpkg-deb -f "$deb" Depends)
  for lib in libfastrtps2.9 libfastcdr1 libspdlog libsundials-cvode libyaml-cpp; do
    echo "$depends" | grep -q "$lib" || fail "Depends lacks $lib: $depends"
  done
  dpkg-deb -x "$deb" "$WORK/root"
  R="$WORK/root"
  for f in usr/bin/roadrig usr/share/roadrig/qos/local.xml usr/share/roadrig/qos/lab.xml \
           usr/share/roadrig/scenarios/paper/step.yaml usr/share/roadrig/scenarios/vehicles/paper_table1.yaml \
           usr/share/roadrig/systemd/run.env usr/share/doc/roadrig/lab.md \
           usr/lib/systemd/system/roadrig-plant@.service usr/lib/systemd/system/roadrig-road@.service \
           usr/lib/systemd/system/roadrig-driver@.service usr/lib/systemd/system/roadrig-monitor@.service; do
    [ -e "$R/$f" ] || fail "not in the package: /$f"
  done
  grep -q "exec /usr/bin/roadrig plant" "$R/usr/lib/systemd/system/roadrig-plant@.service" \
    || fail "the plant's unit does not start /usr/bin/roadrig"
  if command -v systemd-analyze > /dev/null; then
    mkdir -p "$WORK/units"
    for role in plant road driver monitor; do
      cp "$R/usr/lib/systemd/system/roadrig-$role@.service" "$WORK/units/roadrig-$role@lab1.service"
    done
    out=$(systemd-analyze verify "$WORK"/units/*.service 2>&1) || fail "systemd-analyze verify: $out"
    [ -z "$out" ] || fail "systemd-analyze verify: $out"
  fi
  # From an unrelated directory: the binary finds its data next to itself (../share/roadrig).
  (cd "$WORK" && "$R/usr/bin/roadrig" run "$R/usr/share/roadrig/scenarios/paper/step.yaml" \
      --out "$WORK/out" --quiet > /dev/null) || fail "the packaged binary failed"
  cmp "$WORK/ref/trace.csv" "$WORK/out/trace.csv" || fail "the packaged binary's trace differs"
  echo "extracted: files, dependencies and units right; the trace is the build's"
  exit 0
fi

# clean: a fresh Debian 12 with only what apt-get pulls for the package.
command -v debootstrap > /dev/null || fail "no debootstrap"
R="$WORK/root"
trap 'for m in proc dev; do umount "$R/$m" 2> /dev/null || true; done' EXIT
debootstrap --variant=minbase bookworm "$R" http://deb.debian.org/debian > "$WORK/debootstrap.log" 2>&1 \
  || fail "debootstrap: $(tail -n 5 "$WORK/debootstrap.log")"
mount -t proc proc "$R/proc"
mount --bind /dev "$R/dev"
cp "$deb" "$R/tmp/"
chroot "$R" sh -c "apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q /tmp/$(basename "$deb")" \
  > "$WORK/apt.log" 2>&1 || fail "apt-get install: $(tail -n 10 "$WORK/apt.log")"
chroot "$R" sh -c "cd /tmp && roadrig run /usr/share/roadrig/scenarios/paper/step.yaml --out /tmp/out --quiet" \
  > "$WORK/run.log" 2>&1 || fail "roadrig run in the clean root: $(tail -n 5 "$WORK/run.log")"
cmp "$WORK/ref/trace.csv" "$R/tmp/out/trace.csv" || fail "the clean root's trace differs"
echo "installed into a fresh Debian 12 with apt-get; roadrig run gives the build's trace"
