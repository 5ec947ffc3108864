// ARGS: -E main -T ps_5_0
// Unknown pragmas are ignored (with a note), pack_matrix is honoured.
#pragma once
#pragma warning(disable : 3206)

float4 main() : SV_Target
{
    return 1.0f;
}
