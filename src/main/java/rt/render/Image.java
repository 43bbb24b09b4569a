package rt.render;

/** A rendered picture: 8-bit RGB packed as 0xRRGGBB, row by row from the top left. */
public record Image(int width, int height, int[] rgb) {
    public int get(int x, int y) { return rgb[y * width + x]; }

    /** round(255·c) with halves rounded up, for c already clamped to [0, 1] (RTS-SPEC §3). */
    static int level(double c) { return (int) (255 * c + 0.5); }
}
