package rt.compare;

import rt.render.Image;

/**
 * How far an actual image is from the expected one, measured on the red, green and blue
 * channels in levels 0–255: the largest channel difference of any pixel and where it first
 * occurs (row by row from the top left), how many pixels have a channel more than
 * {@code threshold} levels off, and the mean squared channel difference (for the PSNR).
 */
public record Difference(int width, int height, int largest, int largestX, int largestY, int threshold, long over,
        double meanSquare) {
    /** Compares two images of the same size. */
    public static Difference of(Image expected, Image actual, int threshold) {
        if (expected.width() != actual.width() || expected.height() != actual.height()) {
            throw new IllegalArgumentException("images of different sizes");
        }
        int[] e = expected.rgb(), a = actual.rgb();
        int largest = 0, at = 0;
        long over = 0, sumSquares = 0;
        for (int i = 0; i < e.length; i++) {
            int p = e[i], q = a[i];
            int dr = Math.abs((p >>> 16 & 255) - (q >>> 16 & 255));
            int dg = Math.abs((p >>> 8 & 255) - (q >>> 8 & 255));
            int db = Math.abs((p & 255) - (q & 255));
            int d = Math.max(dr, Math.max(dg, db));
            if (d > largest) {
                largest = d;
                at = i;
            }
            if (d > threshold) over++;
            sumSquares += dr * dr + dg * dg + db * db;
        }
        int w = expected.width();
        return new Difference(w, expected.height(), largest, w == 0 ? 0 : at % w, w == 0 ? 0 : at / w, threshold, over,
                e.length == 0 ? 0 : sumSquares / (3.0 * e.length));
    }

    /** The largest of the three channel differences of two 0xRRGGBB pixels. */
    static int pixel(int p, int q) {
        return Math.max(Math.abs((p >>> 16 & 255) - (q >>> 16 & 255)),
                Math.max(Math.abs((p >>> 8 & 255) - (q >>> 8 & 255)), Math.abs((p & 255) - (q & 255))));
    }

    public long pixels() { return (long) width * height; }

    /** Percentage of pixels more than {@link #threshold} levels off. */
    public double percentOver() { return pixels() == 0 ? 0 : 100.0 * over / pixels(); }

    /** Peak signal-to-noise ratio in dB, 10·log10(255² / MSE); infinite for equal images. */
    public double psnr() { return meanSquare == 0 ? Double.POSITIVE_INFINITY : 10 * Math.log10(255.0 * 255.0 / meanSquare); }
}
