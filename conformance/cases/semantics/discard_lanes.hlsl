// description = """
// discard retires a lane: its outputs are not written and the evaluation reports it in the
// `discarded` leaf; the other lanes run on."""
// function = "Clip"
// tags = ["semantics", "discard"]
// profile = "ps_5_0"
// [inputs.x]
// values = [-1.0, 0.5, -0.0, 2.0]
// [expect.values]
// return = [0.0, 0.25, 0.0, 4.0]
// discarded = [true, false, false, false]
// [[compare]]
// output = "return"
// rule = "exact"
// source = "x * x is exact for these inputs; the other outputs of a discarded lane are unspecified by the eval contract and not compared"
// [not_run]
// glslang = "the witness runs functions as compute shaders, where discard does not exist (GLSL 4.30 s6.4: fragment shaders only)"
float Clip(float x)
{
    if (x < 0.0f)
        discard;
    return x * x;
}
