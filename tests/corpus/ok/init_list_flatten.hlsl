// ARGS: -E main -T ps_5_0
// Initializer lists flatten: scalars fill vector elements of an array in order,
// and an unsized array takes its length from the initializer.
static const float2 kPairs[2] = { 1.0f, 2.0f, 3.0f, 4.0f };
static const float kWeights[] = { 0.25f, 0.5f, 0.25f };

float4 main() : SV_Target
{
    return float4(kPairs[0], kPairs[1].y, kWeights[2]);
}
