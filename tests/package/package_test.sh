#!/usr/bin/env bash
# The installed package (cmake/RoadrigPackage.cmake), tried as another project and a user would:
#   1. `cmake --install` of the build tree into a prefix, then the prefix moved elsewhere;
#   2. a small project outside the tree (consumer/) finds it with find_package(roadrig), builds
#      against roadrig::types and roadrig::plant_core, and runs;
#   3. the moved binary, started from an unrelated directory, runs a scenario of its share/
#      folder (its default vehicle, the paper's sweep file and its QoS file found next to it),
#      and its trace is byte for byte the one of the build tree's binary;
#   4. the binary holds no path of the source tree it was built from.
# Usage: package_test.sh BUILD_DIR SOURCE_DIR WORK_DIR DOMAIN
set -euo pipefail
BUILD="$1" SRC="$2" WORK="$3" DOMAIN="$4"
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$WORK"
mkdir -p "$WORK"
cmake --install "$BUILD" --prefix "$WORK/prefix" > "$WORK/install.log" || fail "cmake --install: $(tail -n 5 "$WORK/install.log")"
mv "$WORK/prefix" "$WORK/moved"
P="$WORK/moved"
for f in bin/roadrig share/roadrig/qos/local.xml share/roadrig/qos/lab.xml \
         share/roadrig/scenarios/paper/step.yaml share/roadrig/scenarios/vehicles/paper_table1.yaml \
         share/roadrig/paper_claims.yaml include/roadrig/idl/roadrig.h include/roadrig/idl/roadrig.idl \
         include/roadrig/plant/core/model.h lib/cmake/roadrig/roadrigConfig.cmake share/doc/roadrig/README.md \
         share/doc/roadrig/model.md; do
  [ -e "$P/$f" ] || fail "not installed: $f"
done

# 2. Another project.
cmake -S "$SRC/tests/package/consumer" -B "$WORK/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$P" \
  -DCMAKE_BUILD_TYPE=Release > "$WORK/consumer.log" 2>&1 || fail "configure: $(tail -n 20 "$WORK/consumer.log")"
cmake --build "$WORK/consumer" >> "$WORK/consumer.log" 2>&1 || fail "build: $(tail -n 20 "$WORK/consumer.log")"
"$WORK/consumer/consumer" | tee -a "$WORK/consumer.log"
grep -q "$P/include/roadrig/idl/roadrig.idl" "$WORK/consumer.log" || fail "the consumer did not use the moved package"

# 3. The moved binary, from elsewhere, on its own data.
mkdir -p "$WORK/elsewhere"
cd "$WORK/elsewhere"
"$P/bin/roadrig" run "$P/share/roadrig/scenarios/paper/step.yaml" --out moved_run --quiet > /dev/null \
  || fail "the installed binary could not run a scenario from another directory"
"$BUILD/bin/roadrig" run "$SRC/scenarios/paper/step.yaml" --out built_run --quiet > /dev/null
cmp moved_run/trace.csv built_run/trace.csv || fail "the installed binary's trace differs from the build tree's"
"$P/bin/roadrig" case step > case.log 2>&1 || fail "roadrig case (default vehicle): $(tail -n 3 case.log)"
SKIP_DEFAULT_XML=1 "$P/bin/roadrig" launch "$P/share/roadrig/scenarios/paper/step.yaml" --set duration_s=0.5 \
  --domain "$DOMAIN" --run-id "pkg$$" --out launched --quiet > launch.log 2>&1 \
  || fail "launch with the installed QoS file: $(tail -n 5 launch.log)"
[ -s launched/trace.csv ] || fail "the launch wrote no trace"

# 4. No source path inside.
if grep -q -a -F "$SRC/" "$P/bin/roadrig"; then fail "the binary names its source tree ($SRC)"; fi
echo "PASS package"
