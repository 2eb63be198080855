#!/usr/bin/env bash
# The game runtime's symbols (ctest `capi.runtime_symbols`): libneatfx.so exports nothing but the
# C API's nfx_* functions, and neither libneatfx.so nor libneatfx.a holds research code (XOR, graph
# walk: src/research/) or the search (population, species, the search toward a target:
# src/search/, the tools' library, not the game's). Usage: check_runtime_symbols.sh SO A [NM]
set -u
so=${1:?usage: check_runtime_symbols.sh libneatfx.so libneatfx.a [nm]}
ar_lib=${2:?usage: check_runtime_symbols.sh libneatfx.so libneatfx.a [nm]}
nm=${3:-nm}
fail=0
bad() { echo "FAIL: $*"; fail=1; }

# Demangled names (nm -C) that only research and search code define, one extended regex per line.
RESEARCH='
neatfx::experiments::
(^|[^A-Za-z_])(run_xor|xor_settings|xor_fitness|xor_solved|XorRun|XorSummary)([^A-Za-z_]|$)
neatfx::search::
GraphWalkNetwork
(^|[^A-Za-z_])(fit_bench_genome|bench_effect)([^A-Za-z_]|$)
'

# 1. The dynamic symbol table: every defined symbol is an nfx_* one. No exception is needed for
#    linker-generated symbols: the version script (src/capi/neatfx.map, `local: *`) keeps _init
#    and _fini local too, and GNU ld defines no _edata, _end or __bss_start under it.
exports=$("$nm" -D --defined-only --format=posix "$so") || { bad "$nm -D $so failed"; exit 1; }
api=$(awk '$1 ~ /^nfx_/ && $2 == "T"' <<<"$exports" | wc -l)
[[ $api -ge 30 ]] || bad "$so exports $api nfx_* functions; the C API has more than 30"
others=$(awk '$1 !~ /^nfx_/' <<<"$exports")
[[ -z $others ]] || bad "$so exports more than the nfx_* functions:"$'\n'"$others"

# 2. No research code in either library, also among local symbols (nm -C reads the full symbol
#    table). The check would pass vacuously on a stripped library, so each must show core code.
check_no_research() {
    local lib=$1 names
    names=$("$nm" -C "$lib" 2>/dev/null) || { bad "$nm -C $lib failed"; return; }
    grep -q 'neatfx::fx::System::' <<<"$names" ||
        bad "$lib: no neatfx::fx::System symbols visible (stripped?), so nothing is checked"
    while IFS= read -r re; do
        [[ -z $re ]] && continue
        local hits
        hits=$(grep -E -- "$re" <<<"$names" | head -5)
        [[ -z $hits ]] || bad "$lib holds research code (/$re/):"$'\n'"$hits"
    done <<<"$RESEARCH"
}
check_no_research "$so"
check_no_research "$ar_lib"

# 3. The archive's members: the core's objects and the C API, no research object files.
members=$(ar t "$ar_lib") || { bad "ar t $ar_lib failed"; exit 1; }
grep -qx 'neatfx_c.cpp.o' <<<"$members" || bad "$ar_lib: no neatfx_c.cpp.o member"
research_objects=$(grep -E '^(xor|population|species|target_search|graph_walk)\.cpp\.o$' <<<"$members")
[[ -z $research_objects ]] || bad "$ar_lib holds research or search objects: $(tr "\n" " " <<<"$research_objects")"

[[ $fail -eq 0 ]] || exit 1
echo "runtime symbols: ok ($api nfx_* exports, no research code in $(basename "$so") or $(basename "$ar_lib"))"
