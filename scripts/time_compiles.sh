#!/bin/sh
# Compiler launcher that records the cost of every compile, for finding the
# heavy translation units of a build (results/build.md):
#   cmake -S . -B build/NAME -DCMAKE_BUILD_TYPE=Release -DOPTBENCH_CCACHE=OFF \
#     -DCMAKE_CXX_COMPILER_LAUNCHER="$PWD/scripts/time_compiles.sh"
#   OPTBENCH_COMPILE_LOG=$PWD/build/NAME/compile-times.tsv cmake --build build/NAME -j2
# Each compile appends "wall_s<TAB>user_s<TAB>sys_s<TAB>max_rss_kB<TAB>object" to
# $OPTBENCH_COMPILE_LOG (default: compile-times.tsv in the working directory).
# Needs GNU time (/usr/bin/time). A failed compile is logged like the others
# (-q: without GNU time's extra "Command exited" line).
log=${OPTBENCH_COMPILE_LOG:-compile-times.tsv}
object=unknown
prev=
for arg in "$@"; do
  if [ "$prev" = "-o" ]; then object=$arg; fi
  prev=$arg
done
exec /usr/bin/time -q -a -o "$log" -f "%e	%U	%S	%M	$object" "$@"
