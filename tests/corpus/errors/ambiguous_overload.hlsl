// ARGS: -E main -T ps_5_0
float G(float x, int y) { return x; }
float G(int x, float y) { return y; }

float4 main() : SV_Target
{
    return G(1, 1);
}
