package rt.bench;

import rt.render.Image;

/**
 * Error of an 8-bit image against a ground truth: RMSE over all channels of all pixels and
 * the largest channel difference, in 8-bit levels, and the share of pixels with some channel
 * more than 1 level off.
 */
record ImageError(double rmse, int largest, double percentOver1) {
    static ImageError of(Image a, Image truth) {
        if (a.width() != truth.width() || a.height() != truth.height()) throw new IllegalArgumentException("sizes differ");
        double squares = 0;
        int largest = 0, over1 = 0;
        for (int i = 0; i < a.rgb().length; i++) {
            int p = a.rgb()[i], q = truth.rgb()[i], worst = 0;
            for (int shift = 0; shift <= 16; shift += 8) {
                int d = Math.abs(((p >> shift) & 255) - ((q >> shift) & 255));
                squares += (double) d * d;
                worst = Math.max(worst, d);
            }
            largest = Math.max(largest, worst);
            if (worst > 1) over1++;
        }
        int n = a.rgb().length;
        return new ImageError(Math.sqrt(squares / (3.0 * n)), largest, 100.0 * over1 / n);
    }
}
