#!/usr/bin/env bash
# The layering check (ctest `layering`): every #include of a project folder in src/, include/,
# bench/ and examples/ must follow the table below, and every folder of src/ must be in it. Prints
# each violation as FILE:LINE: rule, and exits 1 if there is any. Usage: check_layers.sh SOURCE_DIR
set -u

# The layers, lowest first, each under its one-line comment: a layer may include itself and the
# layers named after it (only ones listed above it, so there are no cycles); `-` is none. A layer
# whose folder does not exist yet (evo, shader, export) is fine.
TABLE='
# include/neatfx/neatfx.h, installed: no src/ header
public    -
# core: genomes, markings, mutation, crossover
neat      -
# core: genome -> program, evaluators, thread pool
net       neat
# core: effect model, particle systems, kernels
fx        neat net
# core: the effect asset and breeding
evo       neat net fx
# core: effect and genome files, atomic writes
io        neat net fx evo
# optimizers of the tools: NEAT population and species, the search toward a target
search    neat net fx evo io
# XOR, graph walk, bench support
research  neat net fx evo io search
# the C API, the game runtime: the core only
capi      public neat net fx evo io
# shader generator over the model; never GL
shader    neat net fx
# OpenGL drawing, EGL contexts, the GPU simulation: the core and the generated shaders
render    neat net fx evo io shader
# image and engine exports over render, shader and the core
export    neat net fx evo io shader render
# reference clips read into frames, their image descriptor: over the images of render
clip      neat net fx evo io shader render
# the gallery store: repository interface, SQLite and PostgreSQL, users and tokens
gallery   neat net fx evo io
# the gallery web pages and their WebGL 2 live previews: HTML, scripts, the generated GLSL ES
web       neat net fx evo io shader render gallery
# neatfx serve and its client (publish, browse): HTTP over the store, the pages and the exports
server    neat net fx evo io shader render export gallery web
# the evolution session, no GUI: the core and the search
iec       neat net fx evo io search
# the editor: all but cli
app       neat net fx evo io search research capi render shader export clip iec gallery web server
# the neatfx command: all
cli       neat net fx evo io search research capi render shader export clip iec gallery web server app
# benchmarks: all but app, cli
bench     neat net fx evo io search research capi render shader export clip iec gallery web server
# examples/: what a game does, through the public C header only
examples  public
'

root=${1:?usage: check_layers.sh SOURCE_DIR}
cd "$root" || exit 2

declare -A allow=()  # layer -> " allowed layers " (spaces around each name)
fail=0
violation() { echo "$1"; fail=1; }

# The table: unique layers, each allowed layer listed above the one that names it.
while read -r layer deps; do
    [[ -z $layer ]] && continue
    [[ -n ${allow[$layer]+x} ]] && violation "check_layers.sh: layer $layer is in the table twice"
    allow[$layer]=" "
    [[ $deps == - ]] && continue
    for d in $deps; do
        [[ -n ${allow[$d]+x} && $d != "$layer" ]] ||
            violation "check_layers.sh: $layer may include $d, which is not listed above it"
        allow[$layer]+="$d "
    done
done <<<"$(sed 's/#.*//' <<<"$TABLE")"

# Every folder of src/ must be placed in the table.
for dir in src/*/; do
    dir=${dir#src/}; dir=${dir%/}
    [[ -n ${allow[$dir]+x} ]] ||
        violation "src/$dir/: folder not in the layer table (tests/layering/check_layers.sh)"
done

# The layer of file $1 into $own: include/ -> public, src/X/... -> X, bench/ and examples/ as named.
layer_of() {
    case $1 in
        include/*) own=public ;;
        bench/*) own=bench ;;
        examples/*) own=examples ;;
        src/*/*) own=${1#src/}; own=${own%%/*} ;;
        *) own="" ;;
    esac
}

# The layer that include $1 names into $to: "" for a system or third-party header (hwy/...),
# "?X" for a folder src/X that the table does not know.
target_layer() {
    local first=${1%%/*}
    to=""
    if [[ -n ${allow[$first]+x} ]]; then to=$first
    elif [[ $first == neatfx && -e include/$1 ]]; then to=public
    elif [[ -d src/$first ]]; then to="?$first"
    fi
}

files=()
while IFS= read -r -d '' f; do files+=("$f"); done < <(
    find src include bench examples -type f \( -name '*.h' -o -name '*.hpp' -o -name '*.c' \
        -o -name '*.cc' -o -name '*.cpp' -o -name '*.inl' \) -print0 2>/dev/null | sort -z)
[[ ${#files[@]} -gt 0 ]] || { echo "check_layers.sh: no sources under $root/src"; exit 2; }

for f in "${files[@]}"; do
    layer_of "$f"
    [[ -n $own ]] || violation "$f: not in a layer folder (a file directly in src/ has no layer)"
done

# Every `#include "X/..."`, `#include <X/...>` and Highway's `#define HWY_TARGET_INCLUDE "X/..."`,
# as FILE:LINE:X/...
directive='[[:space:]]*#[[:space:]]*(include|define[[:space:]]+HWY_TARGET_INCLUDE)[[:space:]]*'
checked=0
while IFS=: read -r f line inc; do
    layer_of "$f"
    [[ -n $own && -n ${allow[$own]+x} ]] || continue  # reported above
    checked=$((checked + 1))
    if [[ $inc == *'#'* || -z $inc ]]; then
        violation "$f:$line: check_layers.sh cannot read this include"; continue
    fi
    if [[ $inc == ../* || $inc == */../* ]]; then
        violation "$f:$line: relative include \"$inc\" (includes are rooted at src/)"; continue
    fi
    [[ $inc == */* ]] || continue  # the same folder, or a system header
    target_layer "$inc"
    if [[ $to == \?* ]]; then
        violation "$f:$line: \"$inc\": src/${to#\?}/ is not in the layer table"
    elif [[ -n $to && $to != "$own" && ${allow[$own]} != *" $to "* ]]; then
        deps=${allow[$own]% }
        violation "$f:$line: $own may not include $to (\"$inc\"); it may include:${deps:- nothing}"
    fi
done < <(grep -HnE "^$directive[\"<]" "${files[@]}" |
         sed -E "s/^([^:]*:[0-9]+:)$directive[\"<]([^\">]*)[\">].*/\1\3/")

[[ $checked -gt 0 ]] || violation "check_layers.sh: no includes found under $root"
if [[ $fail -ne 0 ]]; then
    echo "layering: FAILED (the rules are the table at the top of tests/layering/check_layers.sh)"
    exit 1
fi
echo "layering: ok (${#files[@]} files, $checked includes)"
