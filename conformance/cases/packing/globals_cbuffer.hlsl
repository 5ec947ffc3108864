// description = """
// Non-static globals outside a cbuffer form the implicit $Globals cbuffer, packed by the same
// rules: a float3 then a float share a register."""
// kind = "cbuffer"
// tags = ["packing", "globals"]
float3 gTint;
float  gGain;
float2 gUV;
int    gCount;
