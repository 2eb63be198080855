// Stand-in for the VFX Graph contexts that call the blocks: Initialize, then one Update.
RWStructuredBuffer<float4> nfx_out : register(u0);

[numthreads(64, 1, 1)]
void main(uint3 id : SV_DispatchThreadID)
{
    VFXAttributes a = (VFXAttributes)0;
    a.particleId = id.x;
    float3 systemPosition = float3(1.0, 2.0, 3.0);
    NeatfxInit(a, systemPosition);
    NeatfxUpdate(a, systemPosition, 1.0 / 60.0, 0.5);
    nfx_out[id.x * 3u] = float4(a.position, a.alpha);
    nfx_out[id.x * 3u + 1u] = float4(a.color, a.size);
    nfx_out[id.x * 3u + 2u] = float4(a.velocity, a.age + a.lifetime);
}
