// Stand-in for Unity VFX Graph's VFXAttributes (the attributes neatfx's blocks read and write),
// for tests/shader/test_shader_compile.sh. Not Unity's definition: only the names and types.
struct VFXAttributes
{
    float3 position;
    float3 velocity;
    float3 color;
    float alpha;
    float size;
    float age;
    float lifetime;
    uint particleId;
};
