package rt.compare;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.HashSet;
import java.util.Set;
import org.junit.jupiter.api.Test;
import rt.render.Image;

class HeatMapTest {
    static int maxChannel(int rgb) { return Math.max(rgb >>> 16 & 255, Math.max(rgb >>> 8 & 255, rgb & 255)); }

    @Test
    void everyDifferenceStandsOutFromEveryBackground() {
        int brightest = 0;
        for (int rgb : new int[] {0xffffff, 0xff0000, 0x00ff00, 0x0000ff, 0x808080}) brightest = Math.max(brightest, maxChannel(HeatMap.background(rgb)));
        assertThat(brightest).as("the dimmed expected image").isLessThanOrEqualTo(63);
        for (int d = 1; d <= 255; d++) assertThat(maxChannel(HeatMap.colour(d))).as("ramp at %d", d).isGreaterThanOrEqualTo(190);
    }

    @Test
    void theLegendsLevelsHaveDistinctColours() {
        Set<Integer> colours = new HashSet<>();
        for (int d : HeatMap.LEGEND) colours.add(HeatMap.colour(d));
        assertThat(colours).hasSize(HeatMap.LEGEND.length);
        assertThat(HeatMap.colour(1)).isEqualTo(0x466eff);
        assertThat(HeatMap.colour(64)).isEqualTo(0xff0000);
        assertThat(HeatMap.colour(255)).isEqualTo(0xffffff);
    }

    @Test
    void equalPixelsShowTheExpectedImageDimmedAndDifferentOnesTheRamp() {
        Image e = TestImages.solid(4, 4, 0xc8c8c8);
        Image a = TestImages.painted(e, 1, 1, 2, 2, 0xc8c888); // blue channel 64 lower
        Image heat = HeatMap.of(e, a);
        assertThat(heat.width()).isEqualTo(4);
        assertThat(heat.get(0, 0)).isEqualTo(0x323232); // 200 / 4 = 50
        assertThat(heat.get(1, 1)).isEqualTo(HeatMap.colour(64)).isEqualTo(0xff0000);
    }
}
