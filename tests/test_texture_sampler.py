"""Sampler descriptors: D3D defaults, parsing TOML/JSON files, and their diagnostics."""

from __future__ import annotations

import pytest

from hlslc.diagnostics import CompileError
from hlslc.texture.sampler import FLT_MAX, SamplerDesc, json_key_positions, parse_samplers


def test_defaults_are_d3d11s_default_sampler_state():
    d = SamplerDesc()
    assert (d.Filter, d.address, d.MipLODBias, d.MaxAnisotropy, d.ComparisonFunc) == \
        ("MIN_MAG_MIP_LINEAR", ("CLAMP",) * 3, 0.0, 1, "NEVER")
    assert d.BorderColor == (1.0, 1.0, 1.0, 1.0) and (d.MinLOD, d.MaxLOD) == (-FLT_MAX, FLT_MAX)


def test_filter_parts_and_prefixed_names():
    d = SamplerDesc(Filter="D3D11_FILTER_COMPARISON_MIN_LINEAR_MAG_POINT_MIP_LINEAR",
                    AddressU="D3D11_TEXTURE_ADDRESS_MIRROR_ONCE",
                    ComparisonFunc="D3D11_COMPARISON_LESS_EQUAL")
    assert d.Filter == "COMPARISON_MIN_LINEAR_MAG_POINT_MIP_LINEAR"
    assert (d.min_linear, d.mag_linear, d.mip_linear, d.comparison, d.anisotropic) == \
        (True, False, True, True, False)
    assert d.AddressU == "MIRROR_ONCE" and d.ComparisonFunc == "LESS_EQUAL"
    assert SamplerDesc(Filter="ANISOTROPIC").anisotropic


def test_toml_file():
    text = ('[gsamLinearWrap]\nFilter = "MIN_MAG_MIP_LINEAR"\nAddressU = "WRAP"\n'
            'AddressV = "WRAP"\n\n[gsamShadow]\nFilter = "COMPARISON_MIN_MAG_LINEAR_MIP_POINT"\n'
            'AddressU = "BORDER"\nAddressV = "BORDER"\nBorderColor = [0, 0, 0, 0]\n'
            'ComparisonFunc = "LESS_EQUAL"\nMinLOD = "-FLT_MAX"\nMaxLOD = 0\n')
    got = parse_samplers(text, "s.toml")
    assert got["gsamLinearWrap"].address == ("WRAP", "WRAP", "CLAMP")
    sh = got["gsamShadow"]
    assert sh.comparison and sh.BorderColor == (0.0,) * 4 and sh.MaxLOD == 0.0
    assert sh.MinLOD == -FLT_MAX and sh.name == "gsamShadow"


def test_json_file_and_positions():
    text = ('{\n  "gsamPoint": {\n    "Filter": "MIN_MAG_MIP_POINT",\n    "MipLODBias": 1.5\n'
            '  }\n}\n')
    got = parse_samplers(text, "s.json")
    assert got["gsamPoint"].MipLODBias == 1.5
    pos = json_key_positions(text)
    assert pos[("gsamPoint",)] == (2, 3, 11) and pos[("gsamPoint", "MipLODBias")] == (4, 5, 12)


@pytest.mark.parametrize("text, message", [
    ('[s]\nFiltr = "MIN_MAG_MIP_POINT"\n',
     "s.toml:2:1: error: unknown sampler field 'Filtr' (expected one of: Filter, AddressU, "
     "AddressV, AddressW, MipLODBias, MaxAnisotropy, ComparisonFunc, BorderColor, MinLOD, "
     "MaxLOD)"),
    ('[s]\naddressu = "WRAP"\n',
     "s.toml:2:1: error: unknown sampler field 'addressu' (did you mean 'AddressU'?)"),
    ('[s]\nAddressU = "REPEAT"\n',
     "s.toml:2:1: error: AddressU = 'REPEAT' is not one of WRAP, MIRROR, CLAMP, BORDER, "
     "MIRROR_ONCE"),
    ('[s]\nFilter = "MINIMUM_BILINEAR"\n',  # the reduction prefix with no such base filter
     "s.toml:2:1: error: Filter = 'MINIMUM_BILINEAR' is not one of"),
    ('[s]\nMipLODBias = 20\n',
     "s.toml:2:1: error: MipLODBias = 20.0 is outside [-16, 15.99]"),
    ('[s]\nBorderColor = [1, 2]\n',
     "s.toml:2:1: error: BorderColor must be a list of 4 numbers (R, G, B, A)"),
    ('[s]\nMaxAnisotropy = 2.5\n',
     "s.toml:2:1: error: MaxAnisotropy must be an integer in [0, 16]"),
    ('[s]\nMinLOD = "low"\n', "s.toml:2:1: error: MinLOD must be a number, not a string"),
    ('[s\nFilter = 1\n', "s.toml:1:3: error: invalid TOML"),
    ('x = 1\n', "s.toml:1:1: error: sampler 'x' must be a table of D3D sampler fields"),
])
def test_toml_errors_point_at_the_key(text, message):
    with pytest.raises(CompileError) as info:
        parse_samplers(text, "s.toml")
    assert str(info.value).startswith(message), str(info.value)


def test_json_errors_point_at_the_key():
    text = '{\n  "s": {\n    "Filter": "MIN_MAG_MIP_POINT",\n    "AddressW": 3\n  }\n}\n'
    with pytest.raises(CompileError) as info:
        parse_samplers(text, "s.json")
    assert str(info.value).splitlines()[0] == \
        "s.json:4:5: error: AddressW = 3 is not one of WRAP, MIRROR, CLAMP, BORDER, MIRROR_ONCE"
    with pytest.raises(CompileError) as info:
        parse_samplers('{"s": {"Filter": }}', "s.json")
    assert str(info.value).startswith("s.json:1:18: error: invalid JSON: Expecting value")
