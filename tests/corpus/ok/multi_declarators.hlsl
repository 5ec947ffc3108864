// ARGS: -E main -T ps_5_0
// One declaration with several declarators, some initialised, one an array.
float4 main() : SV_Target
{
    float a = 1.0f, b, c = a + 2.0f;
    int i = 3, arr[2];
    b = c * a;
    arr[0] = i;
    arr[1] = i + 1;
    return float4(a, b, c, arr[1]);
}
