package rt.compare;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import rt.render.Image;

class DifferenceTest {
    @Test
    void equalImagesHaveNoDifferenceAndAnInfinitePsnr() {
        Image a = TestImages.solid(7, 5, 0x336699);
        Difference d = Difference.of(a, a, 1);
        assertThat(d.largest()).isZero();
        assertThat(d.over()).isZero();
        assertThat(d.psnr()).isInfinite();
        assertThat(Tolerance.DEFAULT.allows(d)).isTrue();
    }

    @Test
    void measuresTheLargestChannelDifferenceWhereItIsAndThePixelsOverTheThreshold() {
        Image e = TestImages.solid(10, 10, 0x808080);
        Image a = TestImages.painted(TestImages.painted(e, 2, 3, 4, 4, 0x808083), 9, 9, 10, 10, 0x80ff80); // 2 px off by 3, 1 px by 127
        Difference d = Difference.of(e, a, 2);
        assertThat(d.largest()).isEqualTo(127);
        assertThat(d.largestX()).isEqualTo(9);
        assertThat(d.largestY()).isEqualTo(9);
        assertThat(d.over()).isEqualTo(3);
        assertThat(d.percentOver()).isEqualTo(3.0);
        assertThat(Difference.of(e, a, 3).over()).isEqualTo(1);
        // MSE over the three channels of all 100 pixels: (2·3² + 127²) / 300
        assertThat(d.psnr()).isCloseTo(10 * Math.log10(255.0 * 255 / ((2 * 9 + 127 * 127) / 300.0)), within(1e-9));
    }

    @Test
    void aPixelDiffersByItsWorstChannel() {
        assertThat(Difference.pixel(0x102030, 0x122010)).isEqualTo(0x20);
        assertThat(Difference.pixel(0xff0000, 0x000000)).isEqualTo(255);
    }

    @Test
    void theToleranceCountsTheShareOfPixelsOverItsLevel() {
        Image e = TestImages.solid(10, 10, 0);
        Image a = TestImages.painted(e, 0, 0, 2, 1, 0x050505); // 2 % of pixels, 5 levels off
        assertThat(new Tolerance(1, 0).allows(Difference.of(e, a, 1))).isFalse();
        assertThat(new Tolerance(1, 1.9).allows(Difference.of(e, a, 1))).isFalse();
        assertThat(new Tolerance(1, 2).allows(Difference.of(e, a, 1))).isTrue();
        assertThat(new Tolerance(5, 0).allows(Difference.of(e, a, 5))).isTrue();
        assertThat(new Tolerance(1, 0.1).describe()).isEqualTo("at most 0.1 % of pixels more than 1 level off");
        assertThat(Tolerance.DEFAULT.describe()).isEqualTo("no pixel more than 1 level off");
    }
}
