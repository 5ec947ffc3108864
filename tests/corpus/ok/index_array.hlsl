// ARGS: -E main -T ps_5_0
// Array indexing with constant and dynamic indices, reads and writes, 2-D arrays.
cbuffer cb : register(b0)
{
    float4 gValues[4];
    int gI;
};

float4 main() : SV_Target
{
    float local[3];
    local[0] = 1.0f;
    local[gI] = 2.0f;
    float grid[2][2];
    grid[1][0] = local[2];
    return gValues[gI] + gValues[3] * grid[1][0];
}
