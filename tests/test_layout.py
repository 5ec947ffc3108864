"""Layout tests from documented examples.  Every expected number comes from the cited source
(or, for the Luna cbuffers, is worked out by hand in the comments), never from our output.

Sources, abbreviated below:
  [MS]    Microsoft, "Packing rules for constant variables",
          https://learn.microsoft.com/en-us/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules
  [FXC]   DirectXShaderCompiler tools/clang/test/CodeGenSPIRV/vk.layout.cbuffer.fxc.hlsl
          ("fxc layout:" listing comments of struct S and cbuffer MyCBuffer)
  [FXCM]  DirectXShaderCompiler tools/clang/test/CodeGenSPIRV/vk.layout.cbuffer.fxc.matrix.*.hlsl
  [REGC]  DirectXShaderCompiler tools/clang/test/CodeGenSPIRV/vk.layout.register-c.all.hlsl
  [1202]  https://github.com/microsoft/DirectXShaderCompiler/issues/1202 (fxc listing)
  [1647]  https://github.com/microsoft/DirectXShaderCompiler/issues/1647 (fxc listing, MatTest)
  [3724]  https://github.com/microsoft/DirectXShaderCompiler/issues/3724 (packoffset validation)
  [0034]  LLVM wg-hlsl proposal 0034 "Explicit Padding in Structs and CBuffer Arrays"
          (https://github.com/llvm/wg-hlsl/blob/main/proposals/0034-explicit-padding.md)
  [PO]    llvm-project clang/test/SemaHLSL/packoffset-invalid.hlsl
  [POS]   llvm-project clang/test/SemaHLSL (packoffset struct overlap test: S1/S2 cases)
  [INF3]  wg-hlsl proposal INF-0003 "packoffset attribute" (first example)
  [DXILMD] llvm-project llvm/test/CodeGen/DirectX/Metadata/cbuffer_metadata.ll (an older
          revision's `; Offset:` listing; 16-bit members left out, we have no 16-bit types)
"""

from __future__ import annotations

import pytest
from test_layout_support import cbuffer, offsets, sizes, struct

from hlslc.diagnostics import CompileError, Diagnostics
from hlslc.ir.types import FLOAT, ScalarKind, matrix
from hlslc.layout import BufferLayout, differences, layout_cbuffer, layout_type


def regs(layout: BufferLayout) -> int:
    return layout.padded_size // 16


# --- [MS] the page's size examples (sizes in 16-byte registers) -------------------------------

MS_EXAMPLES = [
    (["float4 Val1", "float2 Val2", "float2 Val3"], 2, {"Val2": 16, "Val3": 24}),
    (["float2 Val1", "float4 Val2", "float2 Val3"], 3, {"Val2": 16, "Val3": 32}),
    (["float1 Val1", "float1 Val2", "float2 Val3"], 1, {"Val2": 4, "Val3": 8}),
    (["float1 Val1", "float2 Val2", "float1 Val3"], 1, {"Val2": 4, "Val3": 12}),
    (["float1 Val1", "float1 Val1b", "float1 Val1c", "float2 Val2"], 2, {"Val2": 16}),
    (["float3 Val1", "float1 Val2"], 1, {"Val2": 12}),
    (["float1 Val1", "float3 Val2"], 1, {"Val2": 4}),
    (["float1 Val1", "float1 Val1b", "float3 Val2"], 2, {"Val2": 16}),
]


@pytest.mark.parametrize("decls,nregs,expect", MS_EXAMPLES, ids=[f"ms{i}" for i in range(8)])
def test_ms_vector_examples(decls, nregs, expect):
    # [MS]: "2 x 16byte elements" etc.; Val2/Val3 "starts a new vector" where commented.
    lay = layout_cbuffer(cbuffer("IE", *decls))
    assert regs(lay) == nregs
    for name, off in expect.items():
        assert offsets(lay)[name] == off


def test_ms_struct_starts_register_float4_first():
    # [MS]: float1 Val1; struct { float4 SVal1; float1 SVal2; } Val2;  -> 3 x 16 bytes,
    # "SVal1 starts a new vector", "SVal2 starts a new vector".
    s = struct("S", "float4 SVal1", "float1 SVal2")
    lay = layout_cbuffer(cbuffer("IE", "float1 Val1", "S Val2", structs={"S": s}))
    val2 = lay.members[1]
    assert val2.offset == 16
    assert [f.offset for f in val2.layout.fields] == [0, 16]
    assert regs(lay) == 3


def test_ms_struct_starts_register_float1_first():
    # [MS]: float1 Val1; struct { float1 SVal1; float4 SVal2; } Val2;  -> 3 x 16 bytes.
    s = struct("S", "float1 SVal1", "float4 SVal2")
    lay = layout_cbuffer(cbuffer("IE", "float1 Val1", "S Val2", structs={"S": s}))
    assert lay.members[1].offset == 16
    assert [f.offset for f in lay.members[1].layout.fields] == [0, 16]
    assert regs(lay) == 3


# --- [0034] LLVM proposal: structs followed by scalars, array tails, doubles -------------------


def test_0034_struct_followed_by_scalar_uses_tail():
    # [0034] cb1: int i; // offset 0 (+12)   S s; // offset 16, size 4   int j; // offset 20
    s = struct("S", "int v")
    lay = layout_cbuffer(cbuffer("cb1", "int i", "S s", "int j", structs={"S": s}))
    assert offsets(lay) == {"i": 0, "s": 16, "j": 20}
    assert sizes(lay)["s"] == 4


def test_0034_padded_arrays():
    # [0034] cb2: float a1[3]; // offset 0, size 4 (+12) * 3;  double3 a2[2]; // offset 48,
    # size 24 (+8) * 2;  uint4 a3[2]; // offset 112, size 16 * 2.  (a4 is float16_t: left out.)
    lay = layout_cbuffer(cbuffer("cb2", "float a1[3]", "double3 a2[2]", "uint4 a3[2]"))
    assert offsets(lay) == {"a1": 0, "a2": 48, "a3": 112}
    a1, a2, a3 = (m.layout for m in lay.members)
    assert (a1.array_stride, a1.size) == (16, 36)
    assert (a2.array_stride, a2.size) == (32, 56)
    assert (a3.array_stride, a3.size) == (16, 32)


def test_0034_packoffset_cb0():
    # [0034] cb0: int x : packoffset(c0.y); float y : packoffset(c1.z);  -> 4 and 24.
    lay = layout_cbuffer(cbuffer("cb0", "int x : packoffset(c0.y)", "float y : packoffset(c1.z)"))
    assert offsets(lay) == {"x": 4, "y": 24}
    assert lay.size == 28 and lay.padded_size == 32


def test_0034_packoffset_out_of_order():
    # [0034]: int x : packoffset(c0.y); float y : packoffset(c0.x);  -- legal, reordered.
    lay = layout_cbuffer(cbuffer("cb0", "int x : packoffset(c0.y)", "float y : packoffset(c0.x)"))
    assert offsets(lay) == {"x": 4, "y": 0}
    assert lay.size == 8


# --- [1202] float3 a; int b[3]; float3 c;  (the array-tail case glslang gets wrong) ------------


def test_1202_array_tail_packing():
    # [1202] fxc: CB_a Offset 0 Size 12; CB_b[3] Offset 16 Size 36; CB_c Offset 52 Size 12.
    lay = layout_cbuffer(cbuffer("MyCbuffer", "float3 CB_a", "int CB_b[3]", "float3 CB_c"))
    assert offsets(lay) == {"CB_a": 0, "CB_b": 16, "CB_c": 52}
    assert sizes(lay) == {"CB_a": 12, "CB_b": 36, "CB_c": 12}
    assert lay.size == 64
    # and std140 disagrees for c (arrays own their tail in GL): 16 + 3*16 = 64.
    assert differences(cbuffer("M", "float3 a", "int b[3]", "float3 c")) == [("c", 52, 64)]


# --- [FXCM] matrices and arrays of matrices -----------------------------------------------------


def test_fxcm_matrix_simple():
    # [FXCM] matrix.simple: float dummy0 // 0 Size 4; float1x2 foo // 16 Size 20; end // 36.
    lay = layout_cbuffer(cbuffer("buffer0", "float dummy0", "float1x2 foo", "float end"))
    assert offsets(lay) == {"dummy0": 0, "foo": 16, "end": 36}
    assert sizes(lay)["foo"] == 20


def test_fxcm_matrix_array():
    # [FXCM] matrix.array: float3x2 foo[7] // 16 Size 220; float1x3 bar[5] // 240 Size 228;
    # float end // 468.  ArrayStride 32 for foo, 48 for bar.
    lay = layout_cbuffer(cbuffer("buffer0", "float dummy0", "float3x2 foo[7]", "float1x3 bar[5]",
                                 "float end"))
    assert offsets(lay) == {"dummy0": 0, "foo": 16, "bar": 240, "end": 468}
    assert sizes(lay) == {"dummy0": 4, "foo": 220, "bar": 228, "end": 4}
    assert lay.members[1].layout.array_stride == 32
    assert lay.members[2].layout.array_stride == 48


def test_1647_fxc_matrices_both_majors():
    # [1647] fxc: mat0 float4x4 // 0; row_major float4x3 mat1 // 64; row_major float3x4 mat2
    # // 128; float3x4 mat3 // 176; row_major float3x4 mat4 // 240; float4 someParam // 288;
    # struct Size 304.
    s = struct("MatTest", "float4x4 mat0", "row_major float4x3 mat1", "row_major float3x4 mat2",
               "float3x4 mat3", "row_major float3x4 mat4", "float4 someParam")
    lay = layout_cbuffer(cbuffer("G", "MatTest matTest", structs={"MatTest": s}))
    mt = lay.members[0].layout
    assert [f.offset for f in mt.fields] == [0, 64, 128, 176, 240, 288]
    assert mt.size == 304
    assert [f.layout.major for f in mt.fields] == ["column", "row", "row", "column", "row",
                                                   None]


# --- [FXC] the big struct S and cbuffer MyCBuffer listing (doubles, matrices, arrays) ----------

S_DECLS = [
    "float scalar1", "double scalar2", "float3 vector1", "float3 vector2", "double3 vector3",
    "double3 vector4", "float2x3 matrix1", "row_major float2x3 matrix2", "float3x2 matrix3",
    "row_major float3x2 matrix4", "float scalarArray1[1]", "double scalarArray2[2]",
    "float3 vectorArray1[1]", "float3 vectorArray2[2]", "double3 vectorArray3[3]",
    "double3 vectorArray4[4]", "float2x3 matrixArray1[1]", "row_major float2x3 matrixArray2[2]",
    "float3x2 matrixArray3[3]", "row_major float3x2 matrixArray4[4]",
]
S_OFFSETS = [0, 8, 16, 32, 48, 80, 112, 160, 192, 224, 272, 288, 320, 336, 368, 464, 592, 640,
             704, 800]


def test_fxc_struct_with_doubles_and_matrices():
    # [FXC] struct S listing: offsets as in S_OFFSETS, "} // Size: 984"; ArrayStride of
    # S[2] is 992 (984 rounded up to a register).
    s = struct("S", *S_DECLS)
    lay = layout_cbuffer(cbuffer("C", "S s", structs={"S": s}))
    sl = lay.members[0].layout
    assert [f.offset for f in sl.fields] == S_OFFSETS
    assert sl.size == 984
    arr = layout_cbuffer(cbuffer("C", "S s[2]", structs={"S": s})).members[0].layout
    assert arr.array_stride == 992 and arr.size == 1976


def test_fxc_cbuffer_listing():
    # [FXC] cbuffer MyCBuffer listing: Offset / Size of each member.
    s = struct("S", *S_DECLS)
    decls = [
        ("float CB_scalar1", 0, 4), ("S CB_sArray[2]", 16, 1976),
        ("float CB_scalarArray1[1]", 2000, 4), ("float3 CB_vectorArray1[1]", 2016, 12),
        ("float3 CB_vector1", 2032, 12), ("float2x3 CB_matrixArray1[1]", 2048, 40),
        ("float3 CB_vector2", 2096, 12), ("double CB_scalarArray2[2]", 2112, 24),
        ("float2x3 CB_matrix1", 2144, 40), ("double3 CB_vector3", 2192, 24),
        ("row_major float2x3 CB_matrix2", 2224, 28),
        ("row_major float2x3 CB_matrixArray2[2]", 2256, 60), ("float3x2 CB_matrix3", 2320, 28),
        ("row_major float3x2 CB_matrix4", 2352, 40), ("float3 CB_vectorArray2[2]", 2400, 28),
        ("float3x2 CB_matrixArray3[3]", 2432, 92), ("double3 CB_vectorArray3[3]", 2528, 88),
        ("row_major float3x2 CB_matrixArray4[4]", 2624, 184), ("double3 CB_vector4", 2816, 24),
        ("double3 CB_vectorArray4[4]", 2848, 120), ("double CB_scalar2", 2968, 8),
        ("float3 CB_vector5", 2976, 12), ("int CB_scalarArray3[3]", 2992, 36),
        ("float3 CB_vector6", 3028, 12),
    ]
    lay = layout_cbuffer(cbuffer("MyCBuffer", *[d for d, _, _ in decls], structs={"S": s}))
    assert [(m.offset, m.layout.size) for m in lay.members] == [(o, n) for _, o, n in decls]
    assert lay.size == 3040 and lay.padded_size == 3040


def test_dxilmd_double_arrays_and_tails():
    # [DXILMD]: double B0[2] // 0; float3 B1[3] // 32; float B2 // 76; double B3[3] // 80;
    # (half B4 // 120: a 4-byte half lands there too); double2 B5[1] // 128; float B6 // 144.
    lay = layout_cbuffer(cbuffer("B", "double B0[2]", "float3 B1[3]", "float B2", "double B3[3]",
                                 "half B4", "double2 B5[1]", "float B6"))
    assert list(offsets(lay).values()) == [0, 32, 76, 80, 120, 128, 144]
    # second cbuffer of the listing: double3 B9[3] // 0, then (16-bit) B10 at 88 = its size.
    assert layout_cbuffer(cbuffer("B0", "double3 B9[3]")).size == 88


# --- register(cN) / packoffset ----------------------------------------------------------------


def test_regc_register_offsets_and_array_sizes():
    # [REGC]: globals with register(cN) (the same placement as packoffset(cN)):
    # offsets 0,16,32,64,96,144,160,192,240,288,336; arr4 size 48, arr2 40, arr3 44.
    decls = ["float x : packoffset(c0)", "float y : packoffset(c1)", "float z : packoffset(c2)",
             "float w : packoffset(c4)", "float2 xy : packoffset(c6)",
             "float3 xyz : packoffset(c9)", "float4 xyzw : packoffset(c10)",
             "float4 arr4[3] : packoffset(c12)", "float2 arr2[3] : packoffset(c15)",
             "float3 arr3[3] : packoffset(c18)", "float s : packoffset(c21)"]
    lay = layout_cbuffer(cbuffer("$Globals", *decls))
    assert list(offsets(lay).values()) == [0, 16, 32, 64, 96, 144, 160, 192, 240, 288, 336]
    assert [sizes(lay)[n] for n in ("arr4", "arr2", "arr3")] == [48, 40, 44]


def test_inf3_packoffset_example():
    # [INF3]: float4 Element1 : packoffset(c0); float1 Element2 : packoffset(c12);
    # float1 Element3 : packoffset(c1.y);
    lay = layout_cbuffer(cbuffer("MyBuffer", "float4 Element1 : packoffset(c0)",
                                 "float1 Element2 : packoffset(c12)",
                                 "float1 Element3 : packoffset(c1.y)"))
    assert offsets(lay) == {"Element1": 0, "Element2": 192, "Element3": 20}


def _errors(cb) -> list[str]:
    diags = Diagnostics()
    with pytest.raises(CompileError):
        layout_cbuffer(cb, diags=diags)
    return [d.message for d in diags.items if d.severity == "error"]


def test_po_overlap():
    # [PO] Overlap: float4 o1 : packoffset(c0); float2 o2 : packoffset(c0.z); -> overlap error.
    msgs = _errors(cbuffer("Overlap", "float4 o1 : packoffset(c0)",
                           "float2 o2 : packoffset(c0.z)"))
    assert len(msgs) == 1 and "'o2'" in msgs[0] and "overlaps member 'o1'" in msgs[0]


def test_po_cross_register():
    # [PO] CrossReg: float4 c1 : packoffset(c0.y); float2 c2 : packoffset(c1.w); both cross.
    msgs = _errors(cbuffer("CrossReg", "float4 c1 : packoffset(c0.y)",
                           "float2 c2 : packoffset(c1.w)"))
    assert len(msgs) == 2
    assert "'c1'" in msgs[0] and "straddle" in msgs[0]
    assert "'c2'" in msgs[1] and "straddle" in msgs[1]


def test_po_aggregates_must_start_register():
    # [PO] Aggregate: ST A1 : packoffset(c0.y); float A2[2] : packoffset(c1.w); both errors.
    # [3724]: fxc "error X3530: register or offset bind c2.y not valid" for a struct at c2.y.
    st = struct("ST", "float s")
    msgs = _errors(cbuffer("Aggregate", "ST A1 : packoffset(c0.y)",
                           "float A2[2] : packoffset(c1.w)", structs={"ST": st}))
    assert len(msgs) == 2
    assert "'A1' is a struct and must start a register" in msgs[0]
    assert "'A2' is an array and must start a register" in msgs[1]


def test_po_double_alignment_and_straddle():
    # [PO] Double: double d : packoffset(c.y) misaligned; double2 at c.z and double3 at c.z
    # cross the register boundary.
    msgs = _errors(cbuffer("Double", "double d : packoffset(c.y)",
                           "double2 d2 : packoffset(c.z)", "double3 d3 : packoffset(c.z)"))
    assert len(msgs) == 3
    assert "'d'" in msgs[0] and "misaligned" in msgs[0]
    assert "'d2'" in msgs[1] and "straddle" in msgs[1]
    assert "'d3'" in msgs[2] and "must start one" in msgs[2]


def test_po_mixing_is_an_error():
    # [PO] Mix (clang warns) and [3724]/DXC #4561 (fxc: "error X3530: cannot mix packoffset
    # elements with nonpackoffset elements in a cbuffer"): we follow fxc, an error.
    msgs = _errors(cbuffer("Mix", "float4 M1 : packoffset(c0)", "float M2",
                           "float M3 : packoffset(c1.y)"))
    assert len(msgs) == 1 and "cannot mix packoffset" in msgs[0] and "'M2'" in msgs[0]


def test_pos_struct_extent_overlaps():
    # [POS] S1 {float a; double b; float c;} is 20 bytes: a float at c1.y passes, c1.x fails.
    # S2 {float3 a; float2 b;} is 24 bytes (b bounces to 16): c1.z passes, c1.y fails.
    s1 = struct("S1", "float a", "double b", "float c")
    s2 = struct("S2", "float3 a", "float2 b")
    ok = layout_cbuffer(cbuffer("CB1Pass", "S1 s1p : packoffset(c0.x)",
                                "float f1p : packoffset(c1.y)", structs={"S1": s1}))
    assert ok.members[0].layout.size == 20 and offsets(ok)["f1p"] == 20
    assert "overlaps member 's1f'" in _errors(cbuffer(
        "CB1Fail", "S1 s1f : packoffset(c0.x)", "float f1f : packoffset(c1.x)",
        structs={"S1": s1}))[0]
    ok2 = layout_cbuffer(cbuffer("CB2Pass", "S2 s2p : packoffset(c0.x)",
                                 "float f2p : packoffset(c1.z)", structs={"S2": s2}))
    assert ok2.members[0].layout.size == 24
    assert "overlaps member 's2f'" in _errors(cbuffer(
        "CB2Fail", "S2 s2f : packoffset(c0.x)", "float f2f : packoffset(c1.y)",
        structs={"S2": s2}))[0]


def test_po_overlap_inside_array_extent():
    # [PO] cbuffer S2: double S23[2] : packoffset(c3); float S24 : packoffset(c3.z) is an
    # overlap (clang counts the array's whole [offset, offset + size) range); S25 at c4.z is ok.
    msgs = _errors(cbuffer("S2", "double S23[2] : packoffset(c3)",
                           "float S24 : packoffset(c3.z)", "float S25 : packoffset(c4.z)"))
    assert len(msgs) == 1 and "'S24'" in msgs[0] and "'S23'" in msgs[0]


def test_packoffset_error_renders_file_line_col():
    cb = cbuffer("Overlap", "float4 o1 : packoffset(c0)", "float2 o2 : packoffset(c0.z)",
                 path="shaders/bad.hlsl")
    with pytest.raises(CompileError) as exc:
        layout_cbuffer(cb)
    text = exc.value.diagnostics[0].render()
    assert text.splitlines()[0].startswith("shaders/bad.hlsl:4:12: error: packoffset of member "
                                           "'o2'")
    assert "note: 'o1' declared here" in text


# --- the reference library's (Luna, chapter 8) cbuffers, worked by hand ------------------------

LIGHT = struct("Light", "float3 Strength", "float FalloffStart", "float3 Direction",
               "float FalloffEnd", "float3 Position", "float SpotPower")


def test_luna_light_struct():
    # Strength 0..12, FalloffStart 12 (fits the register's w), Direction 16, FalloffEnd 28,
    # Position 32, SpotPower 44 -> 48 bytes, exactly three registers.
    lay = layout_type(LIGHT, None)
    assert [(f.name, f.offset) for f in lay.fields] == [
        ("Strength", 0), ("FalloffStart", 12), ("Direction", 16), ("FalloffEnd", 28),
        ("Position", 32), ("SpotPower", 44)]
    assert lay.size == 48


def test_luna_cb_per_object():
    lay = layout_cbuffer(cbuffer("cbPerObject", "float4x4 gWorld", register=0))
    assert offsets(lay) == {"gWorld": 0} and lay.size == 64 and lay.register == 0
    assert lay.members[0].layout.matrix_stride == 16


def test_luna_cb_material():
    # 0 albedo (16) | 16 fresnel float3 + 28 roughness fills the w | 32 a 4x4 matrix (64) -> 96.
    lay = layout_cbuffer(cbuffer("cbMaterial", "float4 gDiffuseAlbedo", "float3 gFresnelR0",
                                 "float gRoughness", "float4x4 gMatTransform"))
    assert offsets(lay) == {"gDiffuseAlbedo": 0, "gFresnelR0": 16, "gRoughness": 28,
                            "gMatTransform": 32}
    assert lay.size == lay.padded_size == 96


def test_luna_cb_pass():
    # Six 4x4 matrices: 0, 64, ..., 320.  gEyePosW 384 (float3) + cbPerObjectPad1 396 fills the
    # register; 400 float2 + 408 float2; 416/420/424/428 four floats; gAmbientLight 432;
    # gLights[16] starts a register at 448, stride 48 (its size is already 3 registers), size
    # 16 * 48 = 768 -> buffer 448 + 768 = 1216.
    lay = layout_cbuffer(cbuffer(
        "cbPass", "float4x4 gView", "float4x4 gInvView", "float4x4 gProj", "float4x4 gInvProj",
        "float4x4 gViewProj", "float4x4 gInvViewProj", "float3 gEyePosW",
        "float cbPerObjectPad1", "float2 gRenderTargetSize", "float2 gInvRenderTargetSize",
        "float gNearZ", "float gFarZ", "float gTotalTime", "float gDeltaTime",
        "float4 gAmbientLight", "Light gLights[16]", structs={"Light": LIGHT}, register=1))
    assert list(offsets(lay).values()) == [0, 64, 128, 192, 256, 320, 384, 396, 400, 408, 416,
                                           420, 424, 428, 432, 448]
    lights = lay.members[-1].layout
    assert lights.array_stride == 48 and lights.size == 768
    assert lay.size == lay.padded_size == 1216
    # Luna padded it by hand to be std140-safe as well: no d3d/std140 differences.
    cb = cbuffer("cbPass", "float3 gEyePosW", "float pad", "float2 rt", "Light gLights[2]",
                 structs={"Light": LIGHT})
    assert differences(cb) == []


# --- types and majors --------------------------------------------------------------------------


def test_layout_type_documented_sizes():
    # The interface's own examples: float a[3] in d3d is 36; float3x3 column_major is 44.
    from hlslc.ir.types import array

    assert layout_type(array(FLOAT, 3), None).size == 36
    m33 = layout_type(matrix(ScalarKind.FLOAT, 3, 3), "column")
    assert (m33.size, m33.matrix_stride, m33.major) == (44, 16, "column")
    # float4x3 column_major occupies 3 registers of 4 floats: 2*16 + 16 = 48.
    assert layout_type(matrix(ScalarKind.FLOAT, 4, 3), "column").size == 48
    assert layout_type(matrix(ScalarKind.FLOAT, 4, 3), "row").size == 60


def test_default_major_applies_when_var_has_none():
    # -Zpr: a matrix member without an explicit major packs row by row.
    cb = cbuffer("C", "float2x3 m", "float f")
    col = layout_cbuffer(cb)
    row = layout_cbuffer(cb, default_major="row")
    assert sizes(col)["m"] == 40 and offsets(col)["f"] == 40  # 40 % 16 + 4 <= 16
    assert sizes(row)["m"] == 28 and offsets(row)["f"] == 28


def test_unknown_rules_rejected():
    with pytest.raises(ValueError):
        layout_cbuffer(cbuffer("C", "float f"), "scalar")
