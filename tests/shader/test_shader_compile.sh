#!/bin/sh
# Compiles what `neatfx export` generates for several effects: the GLSL 4.3 compute shader and the
# WebGL page's GLSL ES 3.00 shaders (the generated step and the renderer's draw passes) with
# glslangValidator, the VFX Graph and Niagara HLSL with its HLSL front end (-D) against stand-ins
# for the engines' attribute structs and pins (tests/shader/stand_ins/). This checks syntax and
# types only, not the engines' behaviour.
# Usage: test_shader_compile.sh NEATFX SCRATCH_DIR
set -u
neatfx=$1
dir=$2
here=$(dirname "$0")
. "$here/../expect.sh"   # fail, expect CODE CMD..., contains TEXT

validate() {  # validate FILE ARGS...: glslangValidator must accept FILE
    source_file=$1; shift
    glslangValidator "$@" "$source_file" >"$dir/glslang.out" 2>&1 ||
        { cat "$dir/glslang.out"; fail "glslangValidator $* $source_file"; }
}

effects="$here/effects/evolved.neatfx"
for a in tanh sine step gaussian; do
    for seed in 1 2; do
        expect 0 "$neatfx" random --class generic --seed $seed --activation $a -o "$dir/g_${a}_$seed.neatfx"
        effects="$effects $dir/g_${a}_$seed.neatfx"
    done
    # hidden nodes and other activations: strong mutations
    expect 0 "$neatfx" mutate "$dir/g_${a}_1.neatfx" --seed 5 --strength 6 -o "$dir/m1_$a.neatfx"
    expect 0 "$neatfx" mutate "$dir/m1_$a.neatfx" --seed 6 --strength 6 -o "$dir/m2_$a.neatfx"
    effects="$effects $dir/m2_$a.neatfx"
done
expect 0 "$neatfx" random --class trail --seed 4 -o "$dir/trail.neatfx"
for f in $effects; do
    b=$(basename "$f" .neatfx)
    expect 0 "$neatfx" export glsl "$f" -o "$dir/$b.comp"
    contains "wrote $dir/$b.comp"
    validate "$dir/$b.comp" -S comp
done
# The WebGL page: its preview data is one JSON line in the script element nfx-preview-data.
webgl_shader() {  # webgl_shader PAGE_DIR NAME OUT: writes the page's shader NAME to OUT
    sed -n 's/^<script type="application\/json" id="nfx-preview-data">\(.*\)<\/script>$/\1/p' "$1/index.html" |
        jq -r ".shaders.$2" >"$3" || fail "no shader $2 in $1/index.html"
    [ -s "$3" ] || fail "shader $2 of $1/index.html is empty"
}
for f in $effects; do
    b=$(basename "$f" .neatfx)
    expect 0 "$neatfx" export webgl "$f" -o "$dir/${b}_web"
    contains "wrote $dir/${b}_web/index.html"
    webgl_shader "$dir/${b}_web" step "$dir/${b}_step.vert"
    head -n 1 "$dir/${b}_step.vert" | grep -qx '#version 300 es' || fail "$b: the step shader is not GLSL ES 3.00"
    validate "$dir/${b}_step.vert" -S vert
done
for s in billboard_vertex:vert particle_fragment:frag tone_vertex:vert tone_fragment:frag; do
    webgl_shader "$dir/evolved_web" "${s%:*}" "$dir/${s%:*}.${s#*:}"
    validate "$dir/${s%:*}.${s#*:}" -S "${s#*:}"
done
# A GLSL 4.3-only word is refused as GLSL ES: the check can fail.
sed 's/^\( *\)float n\([0-9]*\)_sum = /\1precise float n\2_sum = /' "$dir/evolved_step.vert" >"$dir/precise.vert"
cmp -s "$dir/evolved_step.vert" "$dir/precise.vert" && fail "the negative control did not change the step shader"
glslangValidator -S vert "$dir/precise.vert" >/dev/null 2>&1 && fail "GLSL ES accepted precise"
expect 0 "$neatfx" export webgl "$dir/trail.neatfx" -o "$dir/trail_web"
webgl_shader "$dir/trail_web" step "$dir/trail_step.vert"
validate "$dir/trail_step.vert" -S vert
webgl_shader "$dir/trail_web" trail_vertex "$dir/trail_vertex.vert"
validate "$dir/trail_vertex.vert" -S vert
# Beams and planes: control points and corners stepped one vertex each (every velocity frame among
# the seeds, pinned ends, the plane's Vy output), drawn with the renderer's mesh shader.
for c in beam plane; do
    for seed in 1 2 3 4 5; do
        expect 0 "$neatfx" random --class $c --seed $seed -o "$dir/${c}_$seed.neatfx"
        jq '.settings.beam_pin_ends = true' "$dir/${c}_$seed.neatfx" >"$dir/${c}_pinned_$seed.neatfx" || fail "jq"
        for f in "$dir/${c}_$seed.neatfx" "$dir/${c}_pinned_$seed.neatfx"; do
            b=$(basename "$f" .neatfx)
            expect 0 "$neatfx" export webgl "$f" -o "$dir/${b}_web"
            webgl_shader "$dir/${b}_web" step "$dir/${b}_step.vert"
            validate "$dir/${b}_step.vert" -S vert
        done
    done
done
webgl_shader "$dir/plane_1_web" mesh_vertex "$dir/mesh_vertex.vert"
validate "$dir/mesh_vertex.vert" -S vert

for f in $effects "$dir/trail.neatfx"; do
    b=$(basename "$f" .neatfx)
    expect 0 "$neatfx" export vfxgraph "$f" -o "$dir/${b}_vfx.hlsl"
    cat "$here/stand_ins/vfxgraph_before.hlsl" "$dir/${b}_vfx.hlsl" "$here/stand_ins/vfxgraph_after.hlsl" >"$dir/${b}_vfx_test.hlsl"
    validate "$dir/${b}_vfx_test.hlsl" -D -S comp -e main -V -o "$dir/${b}_vfx.spv"
    expect 0 "$neatfx" export niagara "$f" -o "$dir/${b}_niagara.hlsl"
    cat "$dir/${b}_niagara.hlsl" "$here/stand_ins/niagara_after.hlsl" >"$dir/${b}_niagara_test.hlsl"
    validate "$dir/${b}_niagara_test.hlsl" -D -S comp -e main -V -o "$dir/${b}_niagara.spv"
done

# The stand-ins are strict: a generated file with a type error fails the same check.
sed 's/float3 p = float3(rel.x, rel.y, -rel.z);/float3 p = rel.xyzw;/' "$dir/evolved_vfx_test.hlsl" >"$dir/broken.hlsl"
cmp -s "$dir/evolved_vfx_test.hlsl" "$dir/broken.hlsl" && fail "the negative control did not change the file"
glslangValidator -D -S comp -e main -V -o "$dir/broken.spv" "$dir/broken.hlsl" >/dev/null 2>&1 && fail "a type error compiled"

# Classes the back ends cannot express: a clear error, no file.
expect 0 "$neatfx" random --class beam --seed 4 -o "$dir/beam.neatfx"
expect 1 "$neatfx" export glsl "$dir/beam.neatfx" -o "$dir/beam.comp"
contains "the beam class"
[ -e "$dir/beam.comp" ] && fail "a refused export wrote a file"
expect 1 "$neatfx" export niagara "$dir/beam.neatfx" -o "$dir/beam.hlsl"
contains "niagara: the beam class"
expect 1 "$neatfx" export vfxgraph "$here/effects/evolved.neatfx" -o "$dir/no/such/dir/x.hlsl"
contains "x.hlsl"
expect 1 "$neatfx" export godot "$dir/beam.neatfx" -o "$dir/beam_godot"
contains "godot: the beam class"
[ -e "$dir/beam_godot" ] && fail "a refused Godot export made its folder"
expect 1 "$neatfx" export godot "$dir/trail.neatfx" -o "$dir/trail_godot"
contains "godot: the trail class"
expect 1 "$neatfx" export godot "$here/effects/evolved.neatfx" -o "$dir/no/such/dir"
contains "$dir/no/such/dir: not a folder and cannot be made"
: >"$dir/a_file"
expect 1 "$neatfx" export godot "$here/effects/evolved.neatfx" -o "$dir/a_file"
contains "not a folder"
expect 0 "$neatfx" export godot "$here/effects/evolved.neatfx" -o "$dir/godot"
for f in effect.tscn preview.tscn project.godot nfx_particles.shader nfx_draw.shader nfx_preview.shader particle.tres README.md; do
    [ -s "$dir/godot/$f" ] || fail "export godot did not write $f"
done
[ "$failures" = 0 ]
