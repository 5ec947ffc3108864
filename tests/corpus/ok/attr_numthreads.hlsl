// ARGS: -E main -T cs_5_0
// A compute entry point with [numthreads] and the dispatch-thread semantic.
static float gResult;

[numthreads(8, 4, 1)]
void main(uint3 id : SV_DispatchThreadID)
{
    gResult = id.x + id.y * 8;
}
