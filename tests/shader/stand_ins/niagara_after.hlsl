// Stand-in for the Niagara scratch-pad modules whose Custom HLSL nodes hold the bodies: the
// pins as the functions declare them (Particles.*, Engine.*), spawn then one update.
RWStructuredBuffer<float4> nfx_out : register(u0);

[numthreads(64, 1, 1)]
void main(uint3 id : SV_DispatchThreadID)
{
    int uniqueId = int(id.x);
    float3 owner = float3(100.0, 200.0, 300.0);
    float3 position;
    float lifetime;
    NeatfxSpawn(uniqueId, owner, 100.0, position, lifetime);
    float3 nextPosition, velocity;
    float4 color;
    float2 spriteSize;
    NeatfxUpdate(position, 0.0, lifetime, uniqueId, owner, 1.0 / 60.0, 0.5, 100.0, nextPosition, velocity, color, spriteSize);
    nfx_out[id.x * 3u] = float4(nextPosition, lifetime);
    nfx_out[id.x * 3u + 1u] = color;
    nfx_out[id.x * 3u + 2u] = float4(velocity, spriteSize.x + spriteSize.y);
}
