// ARGS: -E CSMain -T cs_5_0
// A compute entry point named by -E, with group and thread ids and a small loop.
static uint gChecksum;

uint Hash(uint x)
{
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    return x;
}

[numthreads(64, 1, 1)]
void CSMain(uint3 dtid : SV_DispatchThreadID, uint3 gid : SV_GroupID, uint gi : SV_GroupIndex)
{
    uint h = 0;
    for (uint i = 0; i < 4; ++i)
    {
        h = Hash(h + dtid.x + i);
    }
    gChecksum = h ^ gid.x ^ gi;
}
