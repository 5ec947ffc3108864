// ARGS: -E main -T ps_5_0
// A local array of structs, filled in a loop and read back.
struct Sample
{
    float3 pos;
    float weight;
};

float4 main() : SV_Target
{
    Sample samples[3];
    for (int i = 0; i < 3; ++i)
    {
        samples[i].pos = float3(i, i * 2, i * 3);
        samples[i].weight = 1.0f / (i + 1);
    }
    float3 acc = 0.0f;
    for (int k = 0; k < 3; ++k)
        acc += samples[k].pos * samples[k].weight;
    return float4(acc, 1.0f);
}
