package rt.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Locale;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import rt.parse.SceneReader;
import rt.scene.Scene;

/**
 * Geometry is double precision: moving a whole scene (camera, lights, surfaces) to the edge of
 * the format's coordinate range, ±9999.9999, must not change its picture.
 */
class TranslationInvarianceTest {
    static String scene(double ox, double oy, double oz) {
        String[] vertices = {
            "0 6 20 0 -0.3 -1", // camera
            "-10 15 10 0 0 0", "12 8 6 0 0 0", // point lights
            "0 0 0 0 1 0", // floor
            "-4 3 -3 3 0 0", "3 2 0 2 0 0", "0 1.2 -8 1.5 0 0", // spheres
            "-6 0.5 2 0 0.7 0.7", "-2 0.5 4 0.3 1 0.2", "-4 4 3 -0.3 1 0.5", // a curved triangle
        };
        StringBuilder s = new StringBuilder("se d s a 3 0.6\n");
        for (String v : vertices) {
            String[] f = v.split(" ");
            s.append(String.format(Locale.ROOT, "vv %.4f %.4f %.4f %s %s %s%n", Double.parseDouble(f[0]) + ox,
                    Double.parseDouble(f[1]) + oy, Double.parseDouble(f[2]) + oz, f[3], f[4], f[5]));
        }
        s.append("cc 0\npl 1 0.6\npl 2 0.4\nvv 0 0 0 -1 -1 -1\ndl 10 0.2\n");
        s.append("am 0.3 0.3 0.3\ndm 0.5 0.5 0.5\nsm 0.3 0.3 0.3 4\nps 3\n");
        s.append("am 0.2 0 0\ndm 0.6 0.1 0.1\nsm 0.6 0.6 0.6 64\nss 4\nss 5\nss 6\n");
        s.append("am 0 0.1 0.2\ndm 0.1 0.4 0.8\nts 7 8 9\n");
        return s.toString();
    }

    static Image render(String text, Mode mode) {
        Scene s = SceneReader.read(text).scene();
        return new Renderer(s, new RenderOptions(128, 128, 1, mode, 2)).render(s.camera());
    }

    @ParameterizedTest
    @EnumSource(Mode.class)
    void aSceneMovedToTheEdgeOfTheRangeLooksTheSame(Mode mode) {
        Image home = render(scene(0, 0, 0), mode);
        Image far = render(scene(9980.1234, -9990.5678, 9985.9999), mode);
        int largest = 0, over1 = 0;
        for (int i = 0; i < home.rgb().length; i++) {
            int a = home.rgb()[i], b = far.rgb()[i], d = 0;
            for (int sh = 0; sh <= 16; sh += 8) d = Math.max(d, Math.abs(((a >> sh) & 255) - ((b >> sh) & 255)));
            largest = Math.max(largest, d);
            if (d > 1) over1++;
        }
        // only pixels whose ray passes within rounding of a silhouette or a shadow edge may differ
        assertThat(100.0 * over1 / home.rgb().length).as("%% pixels more than 1 level off (largest %d)", largest)
                .isLessThanOrEqualTo(0.1);
    }
}
