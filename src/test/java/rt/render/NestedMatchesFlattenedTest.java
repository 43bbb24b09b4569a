package rt.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import rt.parse.SceneReader;
import rt.scene.Scene;

/**
 * Models nested as levels of their own (RTS-SPEC §4's io inside a definition) render the
 * picture of the same scene flattened into one level, copy by copy: random depth, fan-out,
 * transforms (non-uniform and sheared among them), spheres, curved triangles and planes in
 * the innermost model, mirrors and shadows, in both modes. Composing the transforms level by
 * level rounds otherwise than composing them once, so a pixel may move by one level; no more.
 */
class NestedMatchesFlattenedTest {
    @Property(tries = 40)
    void nestedRendersAsFlattened(@ForAll @IntRange(min = 1, max = 4) int depth, @ForAll @IntRange(min = 1, max = 4) int fanout,
            @ForAll @IntRange(min = 0, max = 3) int leaf, @ForAll long seed, @ForAll boolean precise) {
        Scene scene = read(scene(depth, fanout, leaf, seed));
        RenderOptions o = new RenderOptions(40, 32, 1, precise ? Mode.PRECISE : Mode.REFERENCE, 1);
        Image nested = new Renderer(scene, o, true, false, 0, 0).render(scene.camera());
        Image flat = new Renderer(scene, o, true, false, Long.MAX_VALUE, Long.MAX_VALUE).render(scene.camera());
        int apart = 0;
        for (int y = 0; y < o.height(); y++) {
            for (int x = 0; x < o.width(); x++) {
                int a = nested.get(x, y), b = flat.get(x, y);
                for (int shift = 0; shift <= 16; shift += 8) {
                    if (Math.abs((a >> shift & 255) - (b >> shift & 255)) > 1) apart++;
                }
            }
        }
        assertThat(apart).as("channels more than one level apart").isZero();
    }

    /** Both ways of building the same scene really differ: the nested one has levels, the flattened none. */
    @Property(tries = 10)
    void theNestedGeometryHasLevelsAndTheFlattenedNone(@ForAll @IntRange(min = 2, max = 4) int depth, @ForAll long seed) {
        Scene scene = read(scene(depth, 2, 0, seed));
        assertThat(rt.accel.SceneGeometry.of(scene, 0, 0).levelCount()).isEqualTo(depth + 1);
        assertThat(rt.accel.SceneGeometry.of(scene, Long.MAX_VALUE, Long.MAX_VALUE).levelCount()).isZero();
    }

    static Scene read(String text) {
        var r = SceneReader.read(text);
        assertThat(r.diagnostics()).as("messages").isEmpty();
        return r.scene();
    }

    /**
     * Models m0..m{depth}: m0 the leaf (0 a sphere, 1 a curved tetrahedron, 2 both, 3 a
     * sphere and a plane), each further model {@code fanout} placed copies of the one before
     * (and, in m1, a sphere of its own), the scene one copy of the last, seen from the front.
     */
    static String scene(int depth, int fanout, int leaf, long seed) {
        SplittableRandom r = new SplittableRandom(seed);
        StringBuilder b = new StringBuilder("se d s a 1 0.25\nvv 0.2 0.4 7 -0.03 -0.06 -1\ncc 0\nvv -3 5 6 0 0 0\npl 1 0.9\n");
        b.append("dm 0.4 0.45 0.5\nsm 0 0 0 1\nvv 0 -2.5 0 0 1 0\nps 2\n");
        // vertices 3: the leaf's sphere, 4..7 its tetrahedron, 8 its plane, 9 m1's own sphere
        b.append("vv 0 0 0 0.8 0 0\nvv 1 1 1 1 1 1\nvv -1 -1 1 -1 -1 1\nvv -1 1 -1 -1 1 -1\nvv 1 -1 -1 1 -1 -1\n");
        b.append("vv 0 -3 0 0.1 1 0.05\nvv 0 1.5 0 0.3 0 0\n");
        b.append("so m0\ndm 0.9 0.5 0.2\nsm 0.3 0.3 0.3 20\n");
        if (leaf == 0 || leaf == 2 || leaf == 3) b.append("ss 3\n");
        if (leaf == 1 || leaf == 2) b.append("ts 4 5 6\nts 4 7 5\nts 4 6 7\nts 5 7 6\n");
        if (leaf == 3) b.append("ps 8\n");
        b.append("eo h\n");
        for (int k = 1; k <= depth; k++) {
            b.append("so m").append(k).append('\n');
            if (k == 1) b.append("ss 9\n");
            for (int c = 0; c < fanout; c++) {
                b.append("ix\ntx ").append(num(r, 1.5)).append(' ').append(num(r, 1.5)).append(' ').append(num(r, 1.5)).append('\n');
                b.append("rx ").append(num(r, 180)).append(' ').append(num(r, 180)).append(' ').append(num(r, 180)).append('\n');
                double s = 0.5 + 0.2 * r.nextDouble();
                switch (r.nextInt(3)) {
                    case 0 -> b.append("hx ").append(s).append(" 0 0 0 0 ").append(s).append(" 0 0 0 0 ").append(s).append(" 0\n");
                    case 1 -> b.append("hx ").append(s).append(" 0 0 0 0 ").append(0.6 * s).append(" 0 0 0 0 ").append(1.3 * s).append(" 0\n");
                    default -> b.append("hx ").append(s).append(' ').append(0.3 * s).append(" 0 0 0 ").append(s).append(" 0 0 0 0 ").append(s).append(" 0\n");
                }
                b.append("io m").append(k - 1).append('\n');
            }
            b.append("eo h\n");
        }
        return b.append("ix\nio m").append(depth).append('\n').toString();
    }

    private static String num(SplittableRandom r, double range) { return String.valueOf((2 * r.nextDouble() - 1) * range); }
}
