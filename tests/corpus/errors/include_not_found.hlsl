// ARGS: -E main -T ps_5_0
#include "NoSuchFile.hlsli"

float4 main() : SV_Target
{
    return 1.0f;
}
