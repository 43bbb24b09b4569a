package rt.robust;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import rt.render.Image;
import rt.render.Mode;

/**
 * A direction means the same whatever its length (RTS-SPEC §2: normals, light and view
 * directions are normalised): a plane normal, a directional light, corner normals or a view direction written
 * with components of 1e-200 or 1e200 must render exactly as with components of order 1.
 * (Squaring such components underflows to 0 or overflows to ∞.)
 */
class ScaleFreeDirectionsTest {
    static String scene(String k) {
        return "vv 0 -1 0 0 " + k + " 0\nps 0\n" // floor with normal (0, k, 0)
                + "vv 0 0 0 " + k + " -" + k + " -" + k + "\ndl 1 0.8\n" // sun along (k, −k, −k)
                + "vv -1 -0.5 -4 0 0 " + k + "\nvv 1 -0.5 -4 " + k + " 0 " + k + "\nvv 0 1 -4 0 " + k + " " + k + "\nts 2 3 4\n"
                + "vv 2 1.5 2 -" + k + " -" + k + " -" + k + "\ncc 5\n"; // camera looking along (−k, −k, −k)
    }

    @Test
    void tinyAndHugeDirectionsRenderLikeUnitOnes() {
        for (Mode mode : Mode.values()) {
            Image unit = Scenes.render(Scenes.read(scene("1")), mode, 48);
            assertThat(java.util.Arrays.stream(unit.rgb()).distinct().count()).isGreaterThan(3);
            for (String k : new String[] {"1e-200", "3e-170", "1e200", "7e170"}) {
                Image other = Scenes.render(Scenes.read(scene(k)), mode, 48);
                assertThat(other.rgb()).as("%s mode, directions scaled by %s", mode, k).isEqualTo(unit.rgb());
            }
        }
    }
}
