// Shared by every shader (prepended to each when the pipelines are built): the uniforms and
// the colour output. World space: ISO 8855 vehicle frame, metres. Colours are linear RGB.

struct Globals {
    clip_from_world: mat4x4<f32>,
    // xyz: eye position (world).
    eye: vec4<f32>,
    // xyz: unit direction toward the key light (world); w = 1 when the target is not sRGB and
    // the shader must encode its linear colour itself (egui's swapchain), 0 otherwise.
    light: vec4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;

// The sRGB transfer function (IEC 61966-2-1), for targets that do not apply it themselves.
fn encode_srgb(linear: vec3<f32>) -> vec3<f32> {
    let low = linear * 12.92;
    let high = 1.055 * pow(linear, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(high, low, linear <= vec3<f32>(0.0031308));
}

fn output_alpha(linear: vec3<f32>, alpha: f32) -> vec4<f32> {
    let colour = output(linear);
    return vec4<f32>(colour.rgb, alpha);
}

fn output(linear: vec3<f32>) -> vec4<f32> {
    if globals.light.w > 0.5 {
        return vec4<f32>(encode_srgb(linear), 1.0);
    }
    return vec4<f32>(linear, 1.0);
}
