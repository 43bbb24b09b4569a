package rt.golden;

import java.awt.image.BufferedImage;

/** Per-pixel comparison of two same-sized images: largest channel difference and how many pixels exceed a tolerance. */
record ImageCompare(int largest, long over1, long pixels) {
    static ImageCompare of(BufferedImage a, BufferedImage b) {
        if (a.getWidth() != b.getWidth() || a.getHeight() != b.getHeight()) {
            throw new AssertionError("size " + a.getWidth() + "x" + a.getHeight() + ", expected " + b.getWidth() + "x"
                    + b.getHeight());
        }
        int largest = 0;
        long over1 = 0;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                int p = a.getRGB(x, y), q = b.getRGB(x, y), d = 0;
                for (int shift = 0; shift <= 16; shift += 8) d = Math.max(d, Math.abs(((p >> shift) & 255) - ((q >> shift) & 255)));
                largest = Math.max(largest, d);
                if (d > 1) over1++;
            }
        }
        return new ImageCompare(largest, over1, (long) a.getWidth() * a.getHeight());
    }

    double percentOver1() { return 100.0 * over1 / pixels; }

    @Override public String toString() {
        return String.format("largest channel difference %d, %.4f%% of pixels more than 1 level off", largest, percentOver1());
    }
}
