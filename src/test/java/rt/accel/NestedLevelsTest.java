package rt.accel;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import rt.parse.SceneReader;
import rt.render.RenderOptions;
import rt.render.Renderer;
import rt.scene.Scene;

/** Models nested deep are kept as levels: bounded by the models, not the copies, and every level is searched. */
class NestedLevelsTest {
    /**
     * m0 = {@code leaf}; m1..m{depth} each {@code fanout} copies of the one before, scaled by
     * 0.45, the first unmoved and the others a unit away in the xy plane (so the z axis meets
     * only the chain of first copies, down to a leaf at the origin); one copy of m{depth} in
     * the scene, seen down the z axis.
     */
    static String nested(int depth, int fanout, String leaf) {
        StringBuilder b = new StringBuilder("vv 0 0 8 0 0 -1\ncc 0\nvv 0 0 0 1 0 0\nvv -1 -1 0 0 0 1\nvv 1 -1 0 0 0 1\nvv 0 1 0 0 0 1\n");
        b.append("so m0\n").append(leaf).append("eo h\n");
        for (int k = 1; k <= depth; k++) {
            b.append("so m").append(k).append('\n');
            for (int c = 0; c < fanout; c++) {
                double a = Math.toRadians(40 * c); // the others a unit away in the xy plane, clear of the z axis
                b.append("ix\ntx ").append(c == 0 ? 0 : Math.cos(a)).append(' ').append(c == 0 ? 0 : Math.sin(a)).append(" 0\n");
                b.append("hx 0.45 0 0 0 0 0.45 0 0 0 0 0.45 0\nio m").append(k - 1).append('\n');
            }
            b.append("eo h\n");
        }
        return b.append("ix\nio m").append(depth).append('\n').toString();
    }

    /** What {@code rt generate ARGS} writes. */
    static String generated(String... args) {
        var out = new java.io.ByteArrayOutputStream();
        assertThat(rt.tools.Generate.run(args, new java.io.PrintStream(out, true), System.err, "generate")).isZero();
        return out.toString(java.nio.charset.StandardCharsets.UTF_8);
    }

    static Scene read(String text) {
        var r = SceneReader.read(text);
        assertThat(r.diagnostics()).isEmpty();
        return r.scene();
    }

    @Test
    @Timeout(20)
    void tenCopiesNested24DeepAre25LevelsNotTenToThe24Spheres() {
        SceneGeometry g = SceneGeometry.of(read(nested(24, 10, "ss 1\n")));
        assertThat(g.levelCount()).isBetween(20, 25);
        assertThat(g.levelHeight()).isBetween(20, 25);
        assertThat(g.placedSphereCount()).isEqualTo(Long.MAX_VALUE); // 10²⁴, held at the largest long
        assertThat(g.sphereCount()).isZero();
        // a ray down the axis meets the unmoved chain of first copies: the leaf at the origin, scaled by 0.45²⁴
        Intersector x = new Intersector(g, Intersector.accelerate(g));
        Hit h = new Hit();
        assertThat(x.nearest(0, 0, 8, 0, 0, -1, 0, Double.POSITIVE_INFINITY, h)).isTrue();
        assertThat(h.kind).isEqualTo(Hit.SPHERE);
        assertThat(h.depth).isGreaterThan(20);
        assertThat(h.t).isCloseTo(8 - Math.pow(0.45, 24), org.assertj.core.data.Offset.offset(1e-12));
        assertThat(x.occluded(0, 0, 8, 0, 0, -1, 0, 9)).isTrue();
        assertThat(x.occluded(0, 0, 8, 0, 0, -1, 0, 7.999)).as("nothing before the leaf").isFalse();
        assertThat(x.occluded(0, 3, 8, 0, 0, -1, 0, 9)).as("beside the cloud").isFalse();
    }

    @Test
    @Timeout(20)
    void modelsOfNothingNestedDeepPlaceNothingAndAreNeverWalked() {
        Scene s = read(nested(40, 10, ""));
        SceneGeometry g = SceneGeometry.of(s);
        assertThat(g.placedSphereCount()).isZero();
        assertThat(g.levelCount()).isZero();
        assertThat(new Renderer(s, RenderOptions.defaults().withSize(16, 16)).nothingToHit()).isTrue();
    }

    @Test
    @Timeout(20)
    void aTriangleNested24DeepIsOneMeshPlacedThroughTheLevels() {
        SceneGeometry g = SceneGeometry.of(read(nested(24, 10, "ts 2 3 4\n")));
        assertThat(g.storedTriangleCount()).isEqualTo(1);
        assertThat(g.meshCount()).isEqualTo(1);
        Intersector x = new Intersector(g, Intersector.accelerate(g));
        Hit h = new Hit();
        assertThat(x.nearest(0, 0, 8, 0, 0, -1, 0, Double.POSITIVE_INFINITY, h)).isTrue();
        assertThat(h.kind).isEqualTo(Hit.TRIANGLE);
        double[] n = new double[12];
        g.triangleNormals(h, n);
        assertThat(n[2]).isCloseTo(1, org.assertj.core.data.Offset.offset(1e-12)); // the facet faces +z through every level
    }

    @Test
    void theHitsSourceNamesEveryIoLineThatPlacedIt() {
        String text = nested(6, 3, "ss 1\n");
        SceneGeometry g = SceneGeometry.withProvenance(read(text), 0, 0);
        assertThat(g.levelCount()).isEqualTo(7);
        Intersector x = new Intersector(g, Intersector.accelerate(g));
        Hit h = new Hit();
        assertThat(x.nearest(0, 0, 8, 0, 0, -1, 0, Double.POSITIVE_INFINITY, h)).isTrue();
        Provenance.Source src = g.provenance().of(h);
        // the first io of each model (the unmoved copies), outermost first, after the scene's own
        List<Integer> expected = new ArrayList<>();
        String[] lines = text.split("\n");
        for (int i = lines.length - 1; i >= 0; i--) if (lines[i].equals("io m6")) { expected.add(i + 1); break; }
        for (int k = 6; k >= 1; k--) {
            int so = -1;
            for (int i = 0; i < lines.length; i++) if (lines[i].equals("so m" + k)) so = i;
            for (int i = so; ; i++) if (lines[i].equals("io m" + (k - 1))) { expected.add(i + 1); break; }
        }
        assertThat(src.type()).isEqualTo("ss");
        assertThat(src.placedBy()).extracting(Provenance.Placed::line).containsExactlyElementsOf(expected);
        assertThat(src.placedBy()).extracting(Provenance.Placed::model).containsExactly("m6", "m5", "m4", "m3", "m2", "m1", "m0");
    }

    @Test
    void planesInNestedModelsAreCopiedIntoTheWorldOncePerPlacement() {
        // a plane and a sphere in m0, m1 = 3 copies, m2 = 3 copies of m1: 9 planes in the world, the spheres in levels
        String text = "vv 0 0 8 0 0 -1\ncc 0\nvv 0 0 0 1 0 0\nvv 0 -5 0 0 1 0\nso m0\nss 1\nps 2\neo h\n"
                + "so m1\ntx 1 0 0\nio m0\ntx 1 0 0\nio m0\ntx 1 0 0\nio m0\neo h\nso m2\nix\ntx 0 1 0\nio m1\ntx 0 1 0\nio m1\ntx 0 1 0\nio m1\neo h\nix\nio m2\n";
        SceneGeometry nested = SceneGeometry.of(read(text), 0, 0), flat = SceneGeometry.of(read(text));
        assertThat(nested.planeCount()).isEqualTo(9).isEqualTo(flat.planeCount());
        assertThat(nested.placedSphereCount()).isEqualTo(9).isEqualTo(flat.placedSphereCount());
        assertThat(nested.sphereCount()).isZero();
        assertThat(nested.levelCount()).isEqualTo(3);
        for (int i = 0; i < 6 * 9; i++) assertThat(nested.planes[i]).isEqualTo(flat.planes[i]);
    }

    @Test
    void instancesPlacedWithoutTheirPlanesStillPlaceTheirSpheresNestedAndFlat() {
        // m0: a sphere and a plane; m1 places m0 2^12 + 1 times (the last without its plane);
        // the scene places m1 three times, the last two without planes: 2^12 planes in all
        long limit = Scene.MAX_PLACED_PLANES;
        StringBuilder b = new StringBuilder("vv 0 0 8 0 0 -1\ncc 0\nvv 0 0 0 1 0 0\nvv 0 -5 0 0 1 0\nso m0\nss 1\nps 2\neo h\nso m1\n");
        for (int i = 0; i <= limit; i++) b.append("tx 0.001 0 0\nio m0\n");
        b.append("eo h\nix\nio m1\ntx 0 1 0\nio m1\ntx 0 1 0\nio m1\n");
        var r = SceneReader.read(b.toString());
        assertThat(r.diagnostics()).hasSize(2).allSatisfy(d -> assertThat(d.text()).contains("placed without its planes"));
        Scene s = r.scene();
        SceneGeometry nested = SceneGeometry.of(s, 0, 0), flat = SceneGeometry.of(s);
        assertThat(nested.levelCount()).isPositive();
        assertThat(flat.levelCount()).isZero();
        for (SceneGeometry g : List.of(nested, flat)) {
            assertThat(g.planeCount()).isEqualTo((int) limit);
            assertThat(g.placedSphereCount()).isEqualTo(3 * (limit + 1));
        }
        for (int i = 0; i < 6 * (int) limit; i++) assertThat(nested.planes[i]).isEqualTo(flat.planes[i]);
    }

    /** m_k places m_{k−1} twice, moved by {@code step} (0: the same place). */
    static String doubling(int depth, double step) {
        StringBuilder b = new StringBuilder("vv 0 0 5 0 0 -1\ncc 0\nvv 0 0 0 1 0 0\nso m0\nss 1\neo h\n");
        for (int k = 1; k <= depth; k++) b.append("so m").append(k).append("\nix\nio m").append(k - 1).append("\ntx ").append(step)
                .append(" 0 0\nio m").append(k - 1).append("\neo h\n");
        return b.append("ix\nio m").append(depth).append('\n').toString();
    }

    @Test
    @Timeout(20)
    void identicalCopiesPlacedTwiceAThousandLevelsDeepAreOneCopyAndOneRayFindsIt() {
        SceneGeometry g = SceneGeometry.of(read(doubling(999, 0)));
        assertThat(g.levelHeight()).isGreaterThan(900); // one child per level, identical twins dropped
        assertThat(g.placedSphereCount()).isLessThanOrEqualTo(128);
        Intersector x = new Intersector(g, Intersector.accelerate(g));
        Hit h = new Hit();
        assertThat(x.nearest(0, 0, 5, 0, 0, -1, 0, Double.POSITIVE_INFINITY, h)).isTrue();
        assertThat(h.t).isEqualTo(4.0);
        assertThat(x.abandonedQueries()).isZero();
    }

    @Test
    @Timeout(20)
    void copiesARayCannotTellApartCostABoundedSearchThatSaysItGaveUp() {
        // 2^30 spheres within 0.03 of each other: every ray through them would search them all
        SceneGeometry g = SceneGeometry.of(read(doubling(30, 0.001)));
        Intersector x = new Intersector(g, Intersector.accelerate(g));
        Hit h = new Hit();
        assertThat(x.nearest(0, 0, 5, 0, 0, -1, 0, Double.POSITIVE_INFINITY, h)).isTrue();
        assertThat(h.t).isCloseTo(4.0, org.assertj.core.data.Offset.offset(1e-9));
        assertThat(x.occluded(0, 0, 5, 0, 0, -1, 0, 10)).isTrue();
        assertThat(x.abandonedQueries()).isBetween(1L, 2L);
    }

    @Test
    @Timeout(60)
    void bestFirstFindsTheHitsADepthFirstSearchFinds() {
        // generated clouds (turned, overlapping copies), random rays through them
        String[] scenes = {generated("nested", "8", "10", "sphere", "1"), generated("nested", "12", "5", "triangle", "2"),
            generated("nested", "20", "3", "sphere", "3"), generated("nested", "24", "10", "sphere", "4")};
        java.util.Random random = new java.util.Random(19);
        int compared = 0;
        for (String text : scenes) {
            SceneGeometry g = SceneGeometry.of(read(text));
            assertThat(g.levelCount()).isPositive();
            Bvh acc = Intersector.accelerate(g);
            Intersector best = new Intersector(g, acc), depth = new Intersector(g, acc, false);
            Hit a = new Hit(), b = new Hit();
            for (int i = 0; i < 2000; i++) {
                // from a point on a sphere of radius 6 round the cloud towards a point inside it
                double ox = random.nextGaussian(), oy = random.nextGaussian(), oz = random.nextGaussian();
                double n = 6 / Math.sqrt(ox * ox + oy * oy + oz * oz);
                double dx = random.nextDouble() - 0.5 - ox * n, dy = random.nextDouble() - 0.5 - oy * n, dz = random.nextDouble() - 0.5 - oz * n;
                long gaveUp = best.abandonedQueries(), gaveUpDepthFirst = depth.abandonedQueries();
                boolean found = best.nearest(ox * n, oy * n, oz * n, dx, dy, dz, 0, Double.POSITIVE_INFINITY, a);
                boolean foundDepthFirst = depth.nearest(ox * n, oy * n, oz * n, dx, dy, dz, 0, Double.POSITIVE_INFINITY, b);
                // best first never enters more child instances than depth first (so gives up no sooner)
                assertThat(best.abandonedQueries() - gaveUp).isLessThanOrEqualTo(depth.abandonedQueries() - gaveUpDepthFirst);
                if (depth.abandonedQueries() > gaveUpDepthFirst) continue; // each kept what it had found by then
                compared++;
                assertThat(found).as("ray %d of %s", i, text.lines().findFirst().orElse("")).isEqualTo(foundDepthFirst);
                if (!found) continue;
                assertThat(a.t).isEqualTo(b.t);
                assertThat(a.kind).isEqualTo(b.kind);
                assertThat(a.index).isEqualTo(b.index);
                assertThat(a.depth).isEqualTo(b.depth);
                assertThat(java.util.Arrays.copyOf(a.path, a.depth)).isEqualTo(java.util.Arrays.copyOf(b.path, b.depth));
                assertThat(a.instance).isEqualTo(b.instance);
                assertThat(new double[] {a.wa, a.wb, a.wc}).isEqualTo(new double[] {b.wa, b.wb, b.wc});
                assertThat(a.sphereToUnit).isEqualTo(b.sphereToUnit);
                assertThat(a.meshToWorld).isEqualTo(b.meshToWorld);
            }
        }
        assertThat(compared).isGreaterThan(7_900);
    }

    @Test
    @Timeout(60)
    void aShadowSearchFindsAnOccluderWhereverTheNearestSearchFindsAHit() {
        // segments from surfaces inside generated clouds (where a shadow ray starts among the
        // copies beside its surface) and from outside them, in random directions and lengths
        String[] scenes = {generated("nested", "8", "10", "sphere", "1"), generated("nested", "12", "5", "triangle", "2"),
            generated("nested", "24", "10", "sphere", "4")};
        java.util.Random random = new java.util.Random(23);
        int occluded = 0, clear = 0;
        for (String text : scenes) {
            SceneGeometry g = SceneGeometry.of(read(text));
            Intersector x = new Intersector(g, Intersector.accelerate(g));
            Hit h = new Hit();
            for (int i = 0; i < 1500; i++) {
                double ox = random.nextGaussian(), oy = random.nextGaussian(), oz = random.nextGaussian();
                double n = 6 / Math.sqrt(ox * ox + oy * oy + oz * oz);
                ox *= n;
                oy *= n;
                oz *= n;
                if (x.nearest(ox, oy, oz, -ox, -oy, -oz, 0, Double.POSITIVE_INFINITY, h) && random.nextBoolean()) {
                    ox -= h.t * ox; // a point on the surface the ray from outside hit
                    oy -= h.t * oy;
                    oz -= h.t * oz;
                }
                double dx = random.nextGaussian(), dy = random.nextGaussian(), dz = random.nextGaussian();
                double tMin = 1e-7, tMax = random.nextBoolean() ? Double.POSITIVE_INFINITY : 10 * random.nextDouble();
                long gaveUp = x.abandonedQueries();
                boolean hit = x.nearest(ox, oy, oz, dx, dy, dz, tMin, tMax, h);
                boolean blocked = x.occluded(ox, oy, oz, dx, dy, dz, tMin, tMax);
                if (x.abandonedQueries() > gaveUp) continue;
                assertThat(blocked).as("segment %d of %s", i, text.lines().findFirst().orElse("")).isEqualTo(hit);
                if (blocked) occluded++;
                else clear++;
            }
        }
        assertThat(occluded).isGreaterThan(500);
        assertThat(clear).isGreaterThan(500);
    }
}
