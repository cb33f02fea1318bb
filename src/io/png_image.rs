//! PNG images: 8-bit RGBA, sRGB, rows top to bottom.

use std::io::Cursor;

/// A PNG that cannot be written or read.
#[derive(Debug, thiserror::Error)]
pub enum PngError {
    #[error("PNG encoding failed: {0}")]
    Encode(#[from] png::EncodingError),
    #[error("PNG decoding failed: {0}")]
    Decode(#[from] png::DecodingError),
    #[error("expected an 8-bit RGBA PNG, found {0:?} at {1:?} bits")]
    Format(png::ColorType, png::BitDepth),
    #[error("{width}x{height} px needs {expected} bytes of RGBA, got {got}")]
    Size {
        width: u32,
        height: u32,
        expected: usize,
        got: usize,
    },
}

/// Encodes RGBA8 pixels as a PNG file's bytes.
///
/// # Errors
/// [`PngError`] when the buffer does not match the size or encoding fails.
pub fn encode_png(width: u32, height: u32, rgba: &[u8]) -> Result<Vec<u8>, PngError> {
    let expected = width as usize * height as usize * 4;
    if rgba.len() != expected {
        return Err(PngError::Size {
            width,
            height,
            expected,
            got: rgba.len(),
        });
    }
    let mut bytes = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut bytes, width, height);
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header()?;
        writer.write_image_data(rgba)?;
    }
    Ok(bytes)
}

/// Decodes an 8-bit RGBA PNG: (width, height, pixels).
///
/// # Errors
/// [`PngError`] for a corrupt file or another pixel format.
pub fn decode_png(bytes: &[u8]) -> Result<(u32, u32, Vec<u8>), PngError> {
    let mut reader = png::Decoder::new(Cursor::new(bytes)).read_info()?;
    let size = reader.output_buffer_size().unwrap_or(0);
    let mut pixels = vec![0; size];
    let info = reader.next_frame(&mut pixels)?;
    if info.color_type != png::ColorType::Rgba || info.bit_depth != png::BitDepth::Eight {
        return Err(PngError::Format(info.color_type, info.bit_depth));
    }
    pixels.truncate(info.buffer_size());
    Ok((info.width, info.height, pixels))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_pixels() {
        let pixels: Vec<u8> = (0..4 * 3 * 2).map(|i| (i * 11) as u8).collect();
        let bytes = encode_png(3, 2, &pixels).expect("encodes");
        assert_eq!(decode_png(&bytes).expect("decodes"), (3, 2, pixels));
        assert!(encode_png(3, 3, &[0; 4]).is_err());
    }
}
