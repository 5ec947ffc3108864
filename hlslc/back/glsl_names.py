"""GLSL names: the words an HLSL identifier must not become, and the namer that avoids them.

The GLSL writer keeps every HLSL name (structs, fields, functions, locals) unless it clashes
with a GLSL keyword, a reserved word, a built-in type or function the shader could shadow, a
`gl_` name, a name with two consecutive underscores (reserved by GLSL), or a name in the
writer's own reserved space (`hlsl_*` helpers, `hlslc_*` generated names, `*_regs` cbuffer
arrays).  A clashing name gets the stable suffix `_` (then `_1`, `_2`, ... if that is taken
too) -- or, for a reserved prefix, which no suffix frees, the prefix `u_` -- and the rename is
reported.

Invariant: one `Namer` tree per emitted module.  User names go through `Namer.fresh`, which
never hands out a reserved-space name; names the backend itself introduces (the compute
wrapper's buffers and lane index, the stage interface's varyings, loop flags) go through
`Namer.generated`, which draws from the same pool of taken names, so the two can never
collide whatever the HLSL calls its identifiers.
"""

from __future__ import annotations

import re

# GLSL 4.50 keywords and reserved-for-future-use words (spec section 3.6).
_KEYWORDS = """
const uniform buffer shared attribute varying coherent volatile restrict readonly writeonly
atomic_uint layout centroid flat smooth noperspective patch sample invariant precise break
continue do for while switch case default if else subroutine in out inout int void bool true
false float double discard return vec2 vec3 vec4 ivec2 ivec3 ivec4 bvec2 bvec3 bvec4 uint
uvec2 uvec3 uvec4 dvec2 dvec3 dvec4 mat2 mat3 mat4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4
mat4x2 mat4x3 mat4x4 dmat2 dmat3 dmat4 dmat2x2 dmat2x3 dmat2x4 dmat3x2 dmat3x3 dmat3x4 dmat4x2
dmat4x3 dmat4x4 lowp mediump highp precision sampler1D sampler1DShadow sampler1DArray
sampler1DArrayShadow isampler1D isampler1DArray usampler1D usampler1DArray sampler2D
sampler2DShadow sampler2DArray sampler2DArrayShadow isampler2D isampler2DArray usampler2D
usampler2DArray sampler2DRect sampler2DRectShadow isampler2DRect usampler2DRect sampler2DMS
isampler2DMS usampler2DMS sampler2DMSArray isampler2DMSArray usampler2DMSArray sampler3D
isampler3D usampler3D samplerCube samplerCubeShadow isamplerCube usamplerCube
samplerCubeArray samplerCubeArrayShadow isamplerCubeArray usamplerCubeArray samplerBuffer
isamplerBuffer usamplerBuffer image1D iimage1D uimage1D image1DArray iimage1DArray
uimage1DArray image2D iimage2D uimage2D image2DArray iimage2DArray uimage2DArray image2DRect
iimage2DRect uimage2DRect image2DMS iimage2DMS uimage2DMS image2DMSArray iimage2DMSArray
uimage2DMSArray image3D iimage3D uimage3D imageCube iimageCube uimageCube imageCubeArray
iimageCubeArray uimageCubeArray imageBuffer iimageBuffer uimageBuffer struct
common partition active asm class union enum typedef template this resource goto inline
noinline public static extern external interface long short half fixed unsigned superp input
output hvec2 hvec3 hvec4 fvec2 fvec3 fvec4 sampler3DRect filter sizeof cast namespace using
main
"""

# Built-in functions (GLSL 4.50 chapter 8) a user function or variable could shadow.
_BUILTINS = """
radians degrees sin cos tan asin acos atan sinh cosh tanh asinh acosh atanh pow exp log exp2
log2 sqrt inversesqrt abs sign floor trunc round roundEven ceil fract mod modf min max clamp
mix step smoothstep isnan isinf floatBitsToInt floatBitsToUint intBitsToFloat uintBitsToFloat
fma frexp ldexp packUnorm2x16 packSnorm2x16 packUnorm4x8 packSnorm4x8 unpackUnorm2x16
unpackSnorm2x16 unpackUnorm4x8 unpackSnorm4x8 packHalf2x16 unpackHalf2x16 packDouble2x32
unpackDouble2x32 length distance dot cross normalize ftransform faceforward reflect refract
matrixCompMult outerProduct transpose determinant inverse lessThan lessThanEqual greaterThan
greaterThanEqual equal notEqual any all not uaddCarry usubBorrow umulExtended imulExtended
bitfieldExtract bitfieldInsert bitfieldReverse bitCount findLSB findMSB textureSize
textureQueryLod textureQueryLevels textureSamples texture textureProj textureLod
textureOffset texelFetch texelFetchOffset textureProjOffset textureLodOffset textureProjLod
textureProjLodOffset textureGrad textureGradOffset textureProjGrad textureProjGradOffset
textureGather textureGatherOffset textureGatherOffsets atomicCounterIncrement
atomicCounterDecrement atomicCounter atomicAdd atomicMin atomicMax atomicAnd atomicOr
atomicXor atomicExchange atomicCompSwap imageSize imageSamples imageLoad imageStore
imageAtomicAdd imageAtomicMin imageAtomicMax imageAtomicAnd imageAtomicOr imageAtomicXor
imageAtomicExchange imageAtomicCompSwap dFdx dFdy dFdxFine dFdyFine dFdxCoarse dFdyCoarse
fwidth fwidthFine fwidthCoarse interpolateAtCentroid interpolateAtSample interpolateAtOffset
noise1 noise2 noise3 noise4 EmitStreamVertex EndStreamPrimitive EmitVertex EndPrimitive
barrier memoryBarrier memoryBarrierAtomicCounter memoryBarrierBuffer memoryBarrierShared
memoryBarrierImage groupMemoryBarrier
"""

RESERVED: frozenset[str] = frozenset((_KEYWORDS + _BUILTINS).split())

# Names only the backend may spell: helpers (`glsl_helpers`) and generated names.
HELPER_PREFIX = "hlsl_"
GENERATED_PREFIX = "hlslc_"
_PREFIXES = ("gl_", HELPER_PREFIX, GENERATED_PREFIX)

_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


def is_reserved(name: str) -> bool:
    """True when `name` may not appear as a user identifier in the emitted GLSL."""
    return (
        name in RESERVED
        or name.startswith(_PREFIXES)
        or name.endswith("_regs")
        or "__" in name
        or not _IDENT.match(name)
    )


class Namer:
    """Hands out GLSL names for HLSL names: the same name when it is free, else a suffix.

    One Namer per scope of uniqueness (the module's globals, or one function's locals seeded
    with the globals).  `renames` records every HLSL name that had to change.
    """

    def __init__(self, taken: set[str] | None = None, renames: dict[str, str] | None = None):
        self.taken: set[str] = set(taken or ())
        self.renames: dict[str, str] = renames if renames is not None else {}

    def fresh(self, name: str, *, report: bool = True) -> str:
        base = name
        if not _IDENT.match(base):
            base = re.sub(r"[^A-Za-z0-9_]", "_", base) or "v"
            if base[0].isdigit():
                base = "v" + base
        while "__" in base:
            base = base.replace("__", "_")
        if base.startswith(_PREFIXES):
            base = "u_" + base  # a suffix cannot free a reserved prefix
        candidate = base
        if is_reserved(candidate) or candidate in self.taken:
            candidate = base.rstrip("_") + "_"
            n = 1
            while is_reserved(candidate) or candidate in self.taken:
                candidate = f"{base.rstrip('_')}_{n}"
                n += 1
        self.taken.add(candidate)
        if candidate != name and report:
            self.renames[name] = candidate
        return candidate

    def generated(self, name: str) -> str:
        """A name the backend introduces: `name` itself when it is free and not reserved by
        GLSL (`v_TEXCOORD0`, `out_Target0`), else `hlslc_name` (then with a suffix), which no
        user name can take.  Never reported as a rename."""
        if name not in RESERVED and not name.startswith("gl_") and "__" not in name \
                and _IDENT.match(name) and name not in self.taken:
            self.taken.add(name)
            return name
        base = name if name.startswith(GENERATED_PREFIX) else GENERATED_PREFIX + name
        candidate, n = base, 1
        while candidate in self.taken:
            candidate = f"{base}_{n}"
            n += 1
        self.taken.add(candidate)
        return candidate

    def child(self) -> Namer:
        return Namer(self.taken, self.renames)
