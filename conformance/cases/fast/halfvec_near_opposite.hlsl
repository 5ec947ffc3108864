// description = "--fast=halfvec near a = -b (170 to 179.5 degrees): the identity's cancellation, bounded as derived"
// function = "F"
// tags = ["fast", "halfvec"]
// dtypes = ["float32", "float64"]
// executors = ["numpy", "gl"]
// fast = ["halfvec"]
// [inputs.a]
// values = [[-0.6095582842826843, -0.2357591688632965, 0.7568727135658264], [-0.8572357892990112, 0.5117998123168945, 0.056637249886989594], [-0.25120434165000916, -0.8876239061355591, -0.38603129982948303], [0.09836317598819733, -0.8166060447692871, 0.5687524080276489], [0.11933276057243347, 0.5759789943695068, -0.8087075352668762]]
// [inputs.b]
// values = [[0.7209101319313049, 0.1246856227517128, -0.681719958782196], [0.8548154234886169, -0.5180442333221436, 0.03034408949315548], [0.28324952721595764, 0.8836300373077393, 0.3727836012840271], [-0.11467345803976059, 0.8117538094520569, -0.5726305842399597], [-0.11895935237407684, -0.5830843448638916, 0.8036549687385559]]
// [expect]
// oracle = "fast_oracles.py:half_vector"
// [[compare]]
// rule = "abs 1e-2"
// source = "derived (hlslc/passes/fast.py): the scale error (|a|^2 - 1 + |b|^2 - 1) / (2 (1 + a.b)) <= 4u / (2 delta) with delta = 1 + a.b >= 3.8e-5 at 179.5 degrees: 3.1e-3, plus the rounding of 2 + 2 a.b (6u / (2 delta) = 4.7e-3 after the root): <= 7.8e-3.  Shows the rewrite's known weakness: without it the error here is ~1e-7"

float3 F(float3 a, float3 b)
{
    return normalize(a + b);
}
