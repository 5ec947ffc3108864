// ARGS: -E main -T ps_5_0
#define SQR(x) ((x) * (x))

float4 main() : SV_Target
{
    return SQR(1.0f, 2.0f);
}
