package rt.accel;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import rt.math.Affine;
import rt.math.Vec3;
import rt.parse.SceneReader;
import rt.render.Image;
import rt.render.RenderOptions;
import rt.render.Renderer;
import rt.scene.Scene;

/** Instances share one mesh, and render as the same surfaces written out in world space. */
class InstancingTest {
    /** An octahedron with smooth (per-vertex) normals: 8 triangles on 6 vertices. */
    static final String MODEL = """
            rv 0
            vv 1 0 0 1 0 0
            vv -1 0 0 -1 0 0
            vv 0 1 0 0 1 0
            vv 0 -1 0 0 -1 0
            vv 0 0 1 0 0 1
            vv 0 0 -1 0 0 -1
            ts 0 2 4
            ts 2 1 4
            ts 1 3 4
            ts 3 0 4
            ts 2 0 5
            ts 1 2 5
            ts 3 1 5
            ts 0 3 5
            """;
    static final int[][] FACES = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    static final double[][] CORNERS = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static final String VIEW = "vv 0 2 9 0 -0.2 -1\ncc 0\nvv -4 6 8 0 0 0\npl 1 0.9\nse d s a 1 0.3\nrv 2\n";

    /** Per placement: the tx, rx and hx lines before the io. */
    static final String[] PLACEMENTS = {"tx -2 0 0\nrx 10 30 0", "tx 2 0.5 0\nrx 0 -40 20\nhx 1.5 0 0 0 0 0.6 0 0 0 0 1 0",
        "tx 0 -0.5 -2\nhx 1 0.4 0 0 0 1 0 0 0 0 1 0"};

    static Affine placement(int i) {
        Affine[] all = {
            Affine.translation(-2, 0, 0).times(Affine.eulerRotation(10, 30, 0)),
            Affine.translation(2, 0.5, 0).times(Affine.eulerRotation(0, -40, 20)).times(Affine.of(1.5, 0, 0, 0, 0, 0.6, 0, 0, 0, 0, 1, 0)),
            Affine.translation(0, -0.5, -2).times(Affine.of(1, 0.4, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0))};
        return all[i];
    }

    static String instanced() {
        StringBuilder b = new StringBuilder(VIEW).append("so oct\n").append(MODEL).append("eo h\n");
        for (String p : PLACEMENTS) b.append(p).append("\nio oct\nix\n");
        return b.toString();
    }

    /** The same triangles with every corner and normal transformed here (normals by the inverse transpose). */
    static String flattened() {
        StringBuilder b = new StringBuilder(VIEW);
        for (int i = 0; i < PLACEMENTS.length; i++) {
            Affine m = placement(i), inv = m.inverse();
            b.append("rv 0\n");
            for (double[] c : CORNERS) {
                Vec3 p = m.applyToPoint(new Vec3(c[0], c[1], c[2]));
                Vec3 n = inv.applyTransposeToVector(new Vec3(c[0], c[1], c[2])).normalized();
                b.append("vv ").append(p.x()).append(' ').append(p.y()).append(' ').append(p.z()).append(' ')
                        .append(n.x()).append(' ').append(n.y()).append(' ').append(n.z()).append('\n');
            }
            for (int[] f : FACES) {
                // a mirroring transform would reverse the winding; these do not (det > 0)
                b.append("ts ").append(f[0]).append(' ').append(f[1]).append(' ').append(f[2]).append('\n');
            }
        }
        return b.toString();
    }

    static Scene read(String text) {
        var r = SceneReader.read(text);
        assertThat(r.diagnostics()).isEmpty();
        return r.scene();
    }

    @Test
    void aModelPlacedManyTimesIsStoredOnce() {
        StringBuilder b = new StringBuilder("so oct\n").append(MODEL).append("eo h\n");
        for (int i = 0; i < 1000; i++) b.append("tx ").append(i % 37).append(' ').append(i / 37).append(" 0\nio oct\nix\n");
        SceneGeometry g = SceneGeometry.of(read(b.toString()));
        assertThat(g.placedTriangleCount()).isEqualTo(8000);
        assertThat(g.storedTriangleCount()).isEqualTo(8);
        assertThat(g.meshCount()).isEqualTo(1);
        assertThat(g.instanceCount()).isEqualTo(1000);
    }

    @Test
    void aHiddenModelNeverInstancedCostsNothing() {
        SceneGeometry g = SceneGeometry.of(read("so oct\n" + MODEL + "eo h\nvv 0 0 -5 1 0 0\nss 6\n"));
        assertThat(g.meshCount()).isZero();
        assertThat(g.storedTriangleCount()).isZero();
        assertThat(g.sphereCount()).isEqualTo(1);
    }

    @Test
    void instancesRenderAsTheirSurfacesTransformedOneByOne() {
        Scene a = read(instanced()), b = read(flattened());
        assertThat(SceneGeometry.of(a).meshCount()).isEqualTo(1);
        assertThat(SceneGeometry.of(b).meshCount()).isEqualTo(1);
        RenderOptions o = RenderOptions.defaults().withSize(160, 120);
        Image x = new Renderer(a, o).render(a.camera()), y = new Renderer(b, o).render(b.camera());
        int n = x.rgb().length, off = 0, lit = 0;
        for (int i = 0; i < n; i++) {
            int p = x.rgb()[i], q = y.rgb()[i];
            if (p != 0) lit++;
            int d = 0;
            for (int s = 0; s <= 16; s += 8) d = Math.max(d, Math.abs(((p >> s) & 255) - ((q >> s) & 255)));
            if (d > 1) off++;
        }
        assertThat(lit).as("the octahedra are in view").isGreaterThan(n / 20);
        // rounding differs (the instanced rays are intersected in model space): edge pixels only
        assertThat(off).isLessThanOrEqualTo(n / 500);
    }

    @Test
    void theWorldCornersOfAnInstanceAreItsModelCornersTransformed() {
        SceneGeometry g = SceneGeometry.of(read(instanced()));
        double[] w = g.worldTriangleCorners();
        assertThat(w).hasSize(9 * 8 * 3);
        Affine m = placement(1);
        Vec3 expected = m.applyToPoint(new Vec3(CORNERS[FACES[0][0]][0], CORNERS[FACES[0][0]][1], CORNERS[FACES[0][0]][2]));
        int o = 9 * 8; // the second instance's first triangle
        assertThat(new Vec3(w[o], w[o + 1], w[o + 2])).isEqualTo(expected);
    }
}
