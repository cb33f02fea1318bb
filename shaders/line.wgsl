// Unlit line segments: the ground grid and the vehicle axes. World space: ISO 8855, metres.

struct Globals {
    clip_from_world: mat4x4<f32>,
    eye: vec4<f32>,
    // w = 1: encode linear colour as sRGB here (see mesh.wgsl).
    light: vec4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;

// The sRGB transfer function (IEC 61966-2-1), for targets that do not apply it themselves.
fn encode_srgb(linear: vec3<f32>) -> vec3<f32> {
    let low = linear * 12.92;
    let high = 1.055 * pow(linear, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(high, low, linear <= vec3<f32>(0.0031308));
}

fn output(linear: vec3<f32>) -> vec4<f32> {
    if globals.light.w > 0.5 {
        return vec4<f32>(encode_srgb(linear), 1.0);
    }
    return vec4<f32>(linear, 1.0);
}

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
};

@vertex
fn vs_main(@location(0) position: vec3<f32>, @location(1) color: vec4<f32>) -> VertexOut {
    var out: VertexOut;
    out.clip = globals.clip_from_world * vec4<f32>(position, 1.0);
    out.color = color;
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    return output(in.color.rgb);
}
