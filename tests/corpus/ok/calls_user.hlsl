// ARGS: -E main -T ps_5_0
// User function calls: nested calls in expressions, calls as statements, void functions.
static float gCounter = 0.0f;

void Bump()
{
    gCounter += 1.0f;
}

float Square(float x)
{
    return x * x;
}

float SumSquares(float a, float b)
{
    return Square(a) + Square(b);
}

float4 main() : SV_Target
{
    Bump();
    float r = SumSquares(Square(2.0f), 3.0f);
    return float4(r, gCounter, 0.0f, 1.0f);
}
