# Sourced by the build scripts (main.sh, test.sh, sanitize.sh): new build
# folders use Ninja when it is installed (scripts/setup.sh installs it).
# Ninja starts a compile as soon as its own inputs exist, where CMake's
# Makefiles start a target's compiles only when every target it depends on
# is built, and it runs no recursive make per target: the clean Release
# build of everything the tests need took 221 s instead of 241 s on two
# cores, with the same compile work (results/build.md). A folder keeps the
# generator it was configured with (CMake ignores CMAKE_GENERATOR once a
# cache exists), and a CMAKE_GENERATOR set by the caller is kept.
if [[ -z ${CMAKE_GENERATOR:-} ]] && command -v ninja >/dev/null; then
  export CMAKE_GENERATOR=Ninja
fi
