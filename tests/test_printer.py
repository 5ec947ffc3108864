"""The IR text dump: exact text of small programs (written by hand from the HLSL, then
compared), every node kind printed, and byte-identical output across hash seeds."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

from hlslc.compiler import Options, compile_source
from hlslc.ir.printer import dump

REPO = Path(__file__).parent.parent


def ir_text(src: str, **kw) -> str:
    return dump(compile_source(textwrap.dedent(src), "t.hlsl", Options(**kw)).module)


def test_cbuffer_struct_and_conversions():
    src = """
    struct Light { float3 Strength; float FalloffStart; };
    cbuffer cbPass : register(b2) {
        float4x4 gView;
        Light gLights[16];
        float gK : packoffset(c20.y);
    };
    float3 Shade(int i, half h) {
        float m = gLights[i].FalloffStart * 256.0;
        float3 c = 0;
        return c * (h * 2.0) + (float3)gView[i];
    }
    """
    assert ir_text(src) == textwrap.dedent("""\
        module default_major=column

        struct Light {
          float3 Strength;
          float FalloffStart;
        }

        cbuffer cbPass : register(b2) {
          column_major float4x4 gView;
          Light gLights[16];
          float gK : packoffset(c20.y);
        }

        float3 Shade(in int i, in half h) {
          var float m = gLights[i].FalloffStart * 256.0;
          var float3 c = splat<float3>(0.0);
          return (c * splat<float3>(convert<float>(h * 2.0h))) + truncate<float3>(gView[i]);
        }
        """)


def test_statements_loops_calls_and_shadowing():
    src = """
    static const float w[2] = { 1, 2 };
    float g(float x, out float y) { y = x; return x; }
    [numthreads(4, 1, 1)]
    void main(uint3 id : SV_DispatchThreadID) {
        float s = 0;
        [unroll] for (int i = 0; i < 2; i++) {
            float s = w[i];
            if (s > 1) { break; } else { continue; }
        }
        int j = 0;
        do { j += 1; } while (g(j, s) < 3);
        while (true) { discard; }
    }
    """
    assert ir_text(src, entry="main", profile="cs_5_0") == textwrap.dedent("""\
        module entry=main stage=cs default_major=column

        static const float w[2] = float[2]{1.0, 2.0};

        float g(in float x, out float y) {
          y = x;
          return x;
        }

        [numthreads(4, 1, 1)]
        void main(in uint3 id : SV_DispatchThreadID) {
          var float s = 0.0;
          {
            var int i = 0;
            [unroll] loop test_first {
              cond: i < 2
              body:
                var float s#2 = w[i];
                if (s#2 > 1.0) {
                  break;
                } else {
                  continue;
                }
              step:
                i = i + 1;
            }
          }
          var int j = 0;
          loop test_last {
            cond_prelude:
              var float _g;
              _g = call g(convert<float>(j), s);
            cond: _g < 3.0
            body:
              j = j + 1;
          }
          loop test_first {
            cond: true
            body:
              discard;
          }
        }
        """)


def test_remaining_node_kinds():
    src = """
    struct S { float2 a; row_major float2x2 m; };
    float4 f(float4 v, bool3 c, int k, S s) {
        float4 r = float4(v.zy, -v.x, 1);
        r.xyz = c ? r.xyz : v.www;
        int n = ~k << 1u;
        S t = (S)0;
        t.a = s.m._m01_m10;
        r.w = !c.x ? (float)n : length(r.xyz);
        return r;
    }
    """
    assert ir_text(src) == textwrap.dedent("""\
        module default_major=column

        struct S {
          float2 a;
          row_major float2x2 m;
        }

        float4 f(in float4 v, in bool3 c, in int k, in S s) {
          var float4 r = float4(v.zy, -v.x, 1.0);
          r.xyz = c ? r.xyz : v.www;
          var int n = ~k << 1;
          var S t = S{splat<float2>(0.0), splat<float2x2>(0.0)};
          t.a = float2(s.m[0].y, s.m[1].x);
          r.w = !c.x ? convert<float>(n) : length(r.xyz);
          return r;
        }
        """)


def test_dump_is_identical_across_hash_seeds():
    script = (
        "from hlslc.compiler import compile_file, Options\n"
        "from hlslc.ir.printer import dump\n"
        "import sys\n"
        "for e, p in (('VS', 'vs_5_0'), ('PS', 'ps_5_0')):\n"
        "    m = compile_file('reference/Default.hlsl', Options(entry=e, profile=p,"
        " defines={'NUM_POINT_LIGHTS': '2', 'NUM_SPOT_LIGHTS': '1'})).module\n"
        "    sys.stdout.write(dump(m))\n"
    )
    outs = []
    for seed in ("0", "1", "12345"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        res = subprocess.run([sys.executable, "-c", script], cwd=REPO, env=env,
                             capture_output=True, text=True, timeout=60, check=True)
        outs.append(res.stdout)
    assert outs[0] and outs[0] == outs[1] == outs[2]
