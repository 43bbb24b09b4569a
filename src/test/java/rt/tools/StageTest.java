package rt.tools;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.junit.jupiter.api.Assumptions.assumeTrue;
import static rt.tools.StagedScenes.assertSeedFormat;
import static rt.tools.StagedScenes.assertStagedWell;
import static rt.tools.StagedScenes.generate;
import static rt.tools.StagedScenes.read;
import static rt.tools.StagedScenes.triangles;
import static rt.tools.StagedScenes.write;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import rt.math.Vec3;
import rt.scene.Camera;
import rt.scene.Material;
import rt.scene.Scene;
import rt.tools.StagedScenes.Triangle;

class StageTest {
    @TempDir Path dir;

    /** A UV sphere of radius r about c as OBJ text: quads, triangle fans at the poles, no normals; z up when asked. */
    static String sphereObj(double r, Vec3 c, int stacks, boolean zUp) {
        StringBuilder b = new StringBuilder("# a sphere\no ball\n");
        int slices = 2 * stacks;
        for (int i = 0; i <= stacks; i++) {
            double th = Math.PI * i / stacks;
            for (int j = 0; j < (i == 0 || i == stacks ? 1 : slices); j++) {
                double ph = 2 * Math.PI * j / slices;
                double x = r * Math.sin(th) * Math.cos(ph), y = r * Math.cos(th), z = r * Math.sin(th) * Math.sin(ph);
                if (zUp) b.append(String.format(Locale.ROOT, "v %.9f %.9f %.9f%n", c.x() + x, c.y() - z, c.z() + y));
                else b.append(String.format(Locale.ROOT, "v %.9f %.9f %.9f%n", c.x() + x, c.y() + y, c.z() + z));
            }
        }
        // vertex 1: north pole; ring i (1..stacks-1) starts at 2 + (i-1)·slices; the south pole last
        int south = 2 + (stacks - 1) * slices;
        for (int j = 0; j < slices; j++) {
            int k = (j + 1) % slices;
            b.append("f 1 ").append(2 + k).append(' ').append(2 + j).append('\n');
            for (int i = 1; i < stacks - 1; i++) {
                int a = 2 + (i - 1) * slices;
                b.append("f ").append(a + j).append(' ').append(a + k).append(' ').append(a + slices + k).append(' ')
                        .append(a + slices + j).append('\n');
            }
            int last = 2 + (stacks - 2) * slices;
            b.append("f ").append(south).append(' ').append(last + j).append(' ').append(last + k).append('\n');
        }
        return b.toString();
    }

    @Test
    void aGeneratedModelWithoutNormalsIsStagedWell() throws IOException {
        Path obj = write(dir, "ball.obj", sphereObj(1.5, new Vec3(0.3, -2, 0.1), 24, false));
        Scene s = assertStagedWell(generate("obj", "--stage", obj.toString()).rts());
        // the default material: a little specular (it is also the mirror reflectance), never the RTS default k_s = 1
        for (Triangle t : triangles(s)) assertThat(t.material()).isEqualTo(Stage.CLAY);
        assertThat(Stage.CLAY.specular().x()).isLessThan(0.2);
        // smooth: computed corner normals point away from the centre
        Vec3 centre = Vec3.ZERO;
        for (int v = 4; v < s.vertices().count(); v++) centre = centre.plus(s.vertices().position(v));
        centre = centre.times(1.0 / (s.vertices().count() - 4));
        for (Triangle t : triangles(s)) {
            Vec3 out = s.vertices().position(t.a()).minus(centre).normalized();
            assertThat(s.vertices().direction(t.a()).dot(out)).isGreaterThan(0.99);
        }
    }

    static final String CUBE = """
            mtllib cube.mtl
            v 0 0 0
            v 1 0 0
            v 1 1 0
            v 0 1 0
            v 0 0 1
            v 1 0 1
            v 1 1 1
            v 0 1 1
            usemtl blue
            f 1 4 3 2
            f 5 6 7 8
            f 1 2 6 5
            f 2 3 7 6
            usemtl red
            f 4 8 7 3
            usemtl blue
            f 4 1 5 8
            """;

    static final String CUBE_MTL = """
            # two materials
            newmtl red
            Kd 1 0 0
            Ka 0.2 0 0
            Ks 0.1 0.1 0.1
            Ns 10
            newmtl blue
            Kd 0 0 1
            Ks 0.3 0.2 0.1
            Ns 500
            """;

    @Test
    void materialsLandOnTheirFaces() throws IOException {
        write(dir, "cube.mtl", CUBE_MTL);
        Path obj = write(dir, "cube.obj", CUBE);
        StagedScenes.Run run = generate("obj", "--stage", obj.toString());
        assertThat(run.err()).isEmpty();
        Scene s = assertStagedWell(run.rts());
        Material red = new Material(new Vec3(0.2, 0, 0), new Vec3(1, 0, 0), new Vec3(0.1, 0.1, 0.1), 10);
        Material blue = new Material(new Vec3(0, 0, 1), new Vec3(0, 0, 1), new Vec3(0.3, 0.2, 0.1), 128); // Ka from Kd; Ns 500 → 128
        double top = triangles(s).stream().mapToDouble(t -> s.vertices().position(t.a()).y()).max().orElseThrow();
        int reds = 0;
        for (Triangle t : triangles(s)) {
            boolean onTop = s.vertices().position(t.a()).y() == top && s.vertices().position(t.b()).y() == top
                    && s.vertices().position(t.c()).y() == top;
            assertThat(t.material()).isEqualTo(onTop ? red : blue);
            if (onTop) reds++;
        }
        assertThat(reds).isEqualTo(2);
        assertThat(triangles(s)).hasSize(12);
    }

    @Test
    void theBareConversionKeepsMaterialsAndUnits() throws IOException {
        write(dir, "cube.mtl", CUBE_MTL);
        Path obj = write(dir, "cube.obj", CUBE);
        Scene s = read(generate("obj", obj.toString()).rts());
        assertThat(triangles(s)).hasSize(12);
        assertThat(s.vertices().position(0)).isEqualTo(new Vec3(0, 0, 0)); // own units, own place
        assertThat(triangles(s).stream().filter(t -> t.material().diffuse().x() == 1)).hasSize(2);
    }

    @Test
    void whatCannotBeMappedIsReportedWithFileAndLine() throws IOException {
        write(dir, "odd.mtl", """
                Kd 1 1 1
                newmtl odd
                Kd 0.5 0.5 0.5
                map_Kd odd.png
                d 0.5
                Tr 0
                illum 2
                Ni 1.45
                Ke 1 1 1
                Ks spectral odd.rfl
                Ka 2 0 0
                frobnicate 3
                bump odd-bump.png
                """);
        Path obj = write(dir, "odd.obj", "mtllib odd.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl odd\nf 1 2 3\n");
        StagedScenes.Run run = generate("obj", "--stage", obj.toString());
        String mtl = dir.resolve("odd.mtl").toString();
        assertThat(run.err()).contains(
                mtl + ":1: warning: Kd before any newmtl",
                mtl + ":4: warning: map_Kd: textures cannot be mapped",
                mtl + ":5: warning: d 0.5: transparency cannot be mapped",
                mtl + ":7: warning: illum 2 is not mapped",
                mtl + ":8: warning: Ni:",
                mtl + ":9: warning: Ke: emission cannot be mapped",
                mtl + ":10: warning: Ks spectral: only r g b colours",
                mtl + ":11: warning: Ka 2 0 0 is outside [0, 1]; clamped",
                mtl + ":12: warning: unknown statement 'frobnicate'",
                mtl + ":13: warning: bump: textures cannot be mapped");
        assertThat(run.err()).doesNotContain(":6:"); // Tr 0 is opaque: nothing lost
        assertThat(run.err()).doesNotContain("Exception");
        Scene s = assertStagedWell(run.rts());
        Material m = triangles(s).get(0).material();
        assertThat(m.diffuse()).isEqualTo(new Vec3(0.5, 0.5, 0.5));
        assertThat(m.ambient()).isEqualTo(new Vec3(1, 0, 0));
        assertThat(m.specular()).isEqualTo(Vec3.ZERO);
    }

    @Test
    void aMissingMtlOrAnUnknownMaterialGetsTheDefaultWithAMessage() throws IOException {
        write(dir, "some.mtl", "newmtl known\nKd 0 1 0\n");
        Path obj = write(dir, "m.obj", """
                mtllib nowhere.mtl
                mtllib some.mtl
                v 0 0 0
                v 1 0 0
                v 0 1 0
                v 1 1 1
                usemtl lost
                f 1 2 3
                usemtl known
                f 2 4 3
                """);
        StagedScenes.Run run = generate("obj", "--stage", obj.toString());
        assertThat(run.err()).contains(obj + ":1: warning: mtllib: " + dir.resolve("nowhere.mtl") + " is not found beside the OBJ");
        assertThat(run.err()).contains(obj + ":7: warning: usemtl: no material 'lost' in " + dir.resolve("some.mtl"));
        Scene s = assertStagedWell(run.rts());
        assertThat(triangles(s)).extracting(Triangle::material)
                .containsExactlyInAnyOrder(Stage.CLAY, new Material(new Vec3(0, 1, 0), new Vec3(0, 1, 0), Vec3.ZERO, 32));
    }

    @Test
    void anMtlIsFoundBesideTheObjWhereverTheCommandRuns() throws IOException {
        Path sub = Files.createDirectories(dir.resolve("deep/er"));
        write(sub, "cube.mtl", CUBE_MTL);
        Path obj = write(sub, "cube.obj", CUBE.replace("mtllib cube.mtl", "mtllib .\\cube.mtl")); // a Windows path, too
        StagedScenes.Run run = generate("obj", "--stage", obj.toString());
        assertThat(run.err()).isEmpty();
        assertThat(triangles(read(run.rts())).stream().filter(t -> t.material().diffuse().x() == 1)).hasSize(2);
    }

    @Test
    void zUpModelsStandUp() throws IOException {
        // a box 1 × 1 wide and 3 tall along z, wound outwards
        String box = """
                v 0 0 0
                v 1 0 0
                v 1 1 0
                v 0 1 0
                v 0 0 3
                v 1 0 3
                v 1 1 3
                v 0 1 3
                f 1 4 3 2
                f 5 6 7 8
                f 1 2 6 5
                f 2 3 7 6
                f 3 4 8 7
                f 4 1 5 8
                """;
        Path obj = write(dir, "tower.obj", box);
        Scene lying = read(generate("obj", "--stage", obj.toString()).rts());
        Scene standing = assertStagedWell(generate("obj", "--stage", "--up", "z", obj.toString()).rts());
        assertThat(extent(lying).z()).isGreaterThan(2.5 * extent(lying).y());
        Vec3 e = extent(standing);
        assertThat(e.y()).isGreaterThan(2.5 * e.x()).isGreaterThan(2.5 * e.z());
        // a rotation, not a mirror: the computed normals still point out of the box
        Vec3 c = centre(standing);
        for (Triangle t : triangles(standing)) {
            Vec3 p = standing.vertices().position(t.a());
            assertThat(standing.vertices().direction(t.a()).dot(p.minus(c))).isPositive();
        }
        // and a sphere modelled z-up looks the same staged with --up z as one modelled y-up
        Path zs = write(dir, "zs.obj", sphereObj(1, Vec3.ZERO, 12, true));
        Path ys = write(dir, "ys.obj", sphereObj(1, Vec3.ZERO, 12, false));
        assertThat(generate("obj", "--stage", "--up=z", zs.toString()).rts().replace(zs.toString(), "X"))
                .isEqualTo(generate("obj", "--stage", ys.toString()).rts().replace(ys.toString(), "X"));
    }

    static Vec3 extent(Scene s) {
        double[] lo = {1e300, 1e300, 1e300}, hi = {-1e300, -1e300, -1e300};
        for (Triangle t : triangles(s)) {
            for (int v : new int[] {t.a(), t.b(), t.c()}) {
                Vec3 p = s.vertices().position(v);
                double[] q = {p.x(), p.y(), p.z()};
                for (int k = 0; k < 3; k++) {
                    lo[k] = Math.min(lo[k], q[k]);
                    hi[k] = Math.max(hi[k], q[k]);
                }
            }
        }
        return new Vec3(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    }

    static Vec3 centre(Scene s) {
        Vec3 sum = Vec3.ZERO;
        int n = 0;
        for (Triangle t : triangles(s)) {
            sum = sum.plus(s.vertices().position(t.a()));
            n++;
        }
        return sum.times(1.0 / n);
    }

    @Test
    void objFormsIndicesPolygonsCrlfAndGroupingLinesAreRead() throws IOException {
        String obj = String.join("\r\n",
                "# comment", "o thing", "g part", "s 1",
                "v 0 0 0", "v 1 0 0", "v 1 1 0", "v 0 1 0", "v 0.5 0.5 1",
                "vt 0 0", "vt 1 0", "vt 1 1",
                "vn 0 0 -1", "vn 0 0 1",
                "f -5 -2 -3 -4",                 // a quad with relative indices: 2 triangles
                "f 1/1 2/2 5/3",                 // v/vt
                "f 2//2 3//2 5//2",              // v//vn
                "f 3/3/2 4/1/2 5/2/2",           // v/vt/vn
                "f 4 1 5",
                "s off", "g", "f 1 2 3 4 5",     // a pentagon, flat: 3 triangles
                "");
        Path p = write(dir, "forms.obj", obj);
        StagedScenes.Run run = generate("obj", "--stage", p.toString());
        assertThat(run.err()).isEmpty();
        Scene s = read(run.rts());
        assertThat(triangles(s)).hasSize(2 + 4 + 3);
        // the flat pentagon's corners have no direction: RTS shades them flat
        long flat = triangles(s).stream().filter(t -> s.vertices().direction(t.a()).isZero()).count();
        assertThat(flat).isEqualTo(3);
        // a given vn is kept: (0, 0, 1) on the v//vn face
        assertThat(triangles(s).stream().anyMatch(t -> s.vertices().direction(t.a()).equals(new Vec3(0, 0, 1)))).isTrue();
    }

    @Test
    void unsupportedAndMalformedLinesGetOneLineEachThenACount() throws IOException {
        StringBuilder b = new StringBuilder("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 zz\n");
        for (int i = 0; i < 10; i++) b.append("l 1 2\n");
        b.append("curv 0 1 1 2\nfrob 1\nf 1 2\nf 1 2 9\nf 1 2 4\nf 1 x 3\nf 0 1 2\nf 1 2 3\n");
        Path p = write(dir, "junk.obj", b.toString());
        StagedScenes.Run run = generate("obj", "--stage", p.toString());
        assertThat(run.rc()).isZero();
        String err = run.err();
        assertThat(err).contains(p + ":4: warning: v: 'zz' is not a number");
        assertThat(err).contains(p + ":5: warning: l: lines have no surface to render; ignored",
                p + ":7: warning: l:", p + ":15: warning: curv: free-form geometry is not supported",
                p + ":16: warning: unknown statement 'frob'", p + ":17: warning: f needs at least three corners",
                p + ":18: warning: f: corner '9' refers to a vertex not defined (9; 4 so far); face left out",
                p + ":19: warning: f: corner '4' uses a vertex whose line was malformed (4)",
                p + ":20: warning: f: corner 'x' is not of the form", p + ":21: warning: f: corner '0' refers to a vertex not defined (0; 4 so far)");
        assertThat(err).doesNotContain(p + ":8:"); // the fourth l line: counted, not shown
        assertThat(err).contains(p + ": 7 more 'l' warnings not shown");
        assertThat(err).doesNotContain("Exception").doesNotContain("\tat ");
        assertThat(err.lines()).allMatch(l -> l.length() < 200);
        assertThat(triangles(assertStagedWell(run.rts()))).hasSize(1);
    }

    @Test
    void degenerateFacesAreLeftOutAndTheReaderHasNothingToSay() throws IOException {
        Path p = write(dir, "deg.obj", """
                v 0 0 0
                v 1 0 0
                v 0 1 0
                v 2 0 0
                v 0 0 0.00000001
                f 1 2 3
                f 1 1 2
                f 1 2 4
                f 1 5 2
                """);
        StagedScenes.Run run = generate("obj", "--stage", p.toString());
        assertThat(run.err()).contains("3 triangle(s) without area (once rounded to 4 decimals) left out");
        assertThat(triangles(assertStagedWell(run.rts()))).hasSize(1);
        // the bare conversion too (6 decimals)
        StagedScenes.Run bare = generate("obj", p.toString());
        assertThat(bare.err()).contains("3 triangle(s) without area left out");
        assertThat(triangles(read(bare.rts()))).hasSize(1);
    }

    @Test
    void aSingleTriangleAndFlatModelsAreStaged() throws IOException {
        // lying flat: the ground goes a hair below instead of through it
        Path flat = write(dir, "flat.obj", "v 0 0 0\nv 4 0 0\nv 4 0 3\nv 0 0 3\nf 1 4 3 2\n");
        Scene s = assertStagedWell(generate("obj", "--stage", flat.toString()).rts());
        assertThat(StagedScenes.lowest(s) - s.vertices().position(StagedScenes.ground(s).vertex()).y()).isEqualTo(0.001, within(1e-9));
        // standing up, a single triangle
        assertStagedWell(generate("obj", "--stage", write(dir, "one.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").toString()).rts());
        // tilted, thin
        assertStagedWell(generate("obj", "--stage", write(dir, "thin.obj", "v 0 0 0\nv 10 1 0\nv 0 0.5 0.5\nf 1 2 3\n").toString()).rts());
    }

    @Test
    void modelsFarAwayTinyOrHugeFitTheFormat() throws IOException {
        for (double[] c : new double[][] {{1e7, -3e6, 5e5, 1}, {0.001, 0, 0, 1e-5}, {0, 0, 0, 2e5}, {-12345.678, 9876.5, 3, 0.02}}) {
            Path p = write(dir, "far.obj", sphereObj(c[3], new Vec3(c[0], c[1], c[2]), 10, false));
            Scene s = assertStagedWell(generate("obj", "--stage", p.toString()).rts());
            Vec3 e = extent(s);
            double size = Math.max(e.x(), Math.max(e.y(), e.z()));
            assertThat(size).as("staged size of a model %s across", 2 * c[3]).isBetween(Stage.MIN_SIZE, Stage.MAX_SIZE);
        }
    }

    @Test
    void keepUnitsKeepsTheModelWhereItIs() throws IOException {
        Path p = write(dir, "small.obj", sphereObj(0.0123456, new Vec3(3.25, 1.5, -2), 8, false));
        StagedScenes.Run run = generate("obj", "--stage", "--keep-units", p.toString());
        assertThat(run.err()).contains("--keep-units:").contains("need more than the seed format's 4 decimals");
        Scene s = read(run.rts());
        assertThat(centre(s).x()).isCloseTo(3.25, within(1e-3));
        assertThat(extent(s).y()).isCloseTo(2 * 0.0123456, within(1e-6));
        assertThat(StagedScenes.lowest(s)).isEqualTo(s.vertices().position(StagedScenes.ground(s).vertex()).y());
        StagedScenes.assertFramed(run.rts(), 128, 128, 0.4, 3);
    }

    @Test
    void badFilesAndArgumentsGetAClearMessageAndAnExitCode() throws IOException {
        StagedScenes.Run missing = generate("obj", "--stage", dir.resolve("none.obj").toString());
        assertThat(missing.rc()).isEqualTo(3);
        assertThat(missing.err()).isEqualTo("generate: cannot read " + dir.resolve("none.obj") + ": no such file\n");
        assertThat(generate("obj", "--stage", dir.toString()).rc()).isEqualTo(3);
        Path empty = write(dir, "empty.obj", "# nothing\nv 1 2 3\n");
        StagedScenes.Run nothing = generate("obj", "--stage", empty.toString());
        assertThat(nothing.rc()).isEqualTo(1);
        assertThat(nothing.err()).contains("no face to stage");
        assertThat(generate("obj", "--stage", "--up", "w", empty.toString()).rc()).isEqualTo(2);
        assertThat(generate("obj", "--keep-units", empty.toString()).rc()).isEqualTo(2);
        assertThat(generate("obj", "--frob", empty.toString()).rc()).isEqualTo(2);
        assertThat(generate("obj", "--stage").rc()).isEqualTo(2);
        assertThat(generate("obj", "--stage", "--aspect", "0:1", empty.toString()).rc()).isEqualTo(2);
        StagedScenes.Run help = generate("--help");
        assertThat(help.rc()).isZero();
        assertThat(help.out()).contains("--stage", "--up AXIS", "--keep-units", "--aspect W:H", "--turn DEG");
    }

    @Test
    void stagingIsDeterministic() throws IOException {
        Path p = write(dir, "ball.obj", sphereObj(1, new Vec3(1, 2, 3), 10, false));
        assertThat(generate("obj", "--stage", p.toString()).rts()).isEqualTo(generate("obj", "--stage", p.toString()).rts());
    }

    @Test
    void aWiderAspectIsFramedWhenAskedFor() throws IOException {
        Path p = write(dir, "ball.obj", sphereObj(1, Vec3.ZERO, 10, false));
        String rts = generate("obj", "--stage", "--aspect", "3:1", p.toString()).rts();
        StagedScenes.assertFramed(rts, 192, 64, 0.75, 2);
    }

    @Test
    void theScaleIsAPowerOfTenThatKeepsShortEdgesLong() {
        // the bunny: 0.155 across, short edges ~0.0005: 1000 quanta need ×200 → ×1000 (155 units)
        assertThat(Stage.scale(0.155, 0.0005)).isEqualTo(1000);
        // a coarse cube: the size rule wins (at least 10 units)
        assertThat(Stage.scale(1, 1)).isEqualTo(10);
        // detail beyond the format: capped at 1000 units across
        assertThat(Stage.scale(1, 1e-9)).isEqualTo(1000);
        assertThat(Stage.scale(2e5, 100)).isEqualTo(0.001);
    }

    @Test
    void theFramingFitsThePointsWithTheMargin() {
        SplittableRandom r = new SplittableRandom(5);
        for (int trial = 0; trial < 50; trial++) {
            int n = 1 + r.nextInt(40);
            double[] p = new double[3 * n];
            for (int i = 0; i < p.length; i++) p[i] = r.nextDouble(-5, 5) * (i % 3 == 1 ? r.nextDouble() : 1);
            Vec3 d = Stage.direction(r.nextDouble(360), r.nextDouble(5, 80)).times(-1);
            double aspect = r.nextDouble(0.5, 3), margin = 0.1;
            Vec3 eye = Framing.eye(p, 3, n, d, aspect, margin, 0.01);
            Camera cam = Camera.looking(eye, d).orElseThrow();
            double maxX = 0, maxY = 0;
            for (int i = 0; i < n; i++) {
                Vec3 q = new Vec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]).minus(eye);
                double depth = -q.dot(cam.w());
                assertThat(depth).isPositive();
                // image-plane coordinates: the plane is 1 wide at √3/2
                double x = q.dot(cam.u()) / depth * Camera.FOCAL_DISTANCE, y = q.dot(cam.v()) / depth * Camera.FOCAL_DISTANCE;
                maxX = Math.max(maxX, Math.abs(x));
                maxY = Math.max(maxY, Math.abs(y) * aspect);
            }
            if (n < 2) continue;
            // inside the margin, and touching it in one direction
            assertThat(maxX).isLessThanOrEqualTo(0.5 * (1 - margin) + 1e-9);
            assertThat(maxY).isLessThanOrEqualTo(0.5 * (1 - margin) + 1e-9);
            assertThat(Math.max(maxX, maxY)).isGreaterThan(0.5 * (1 - margin) - 1e-6);
        }
    }

    /** The real models beside the project ({@code ../shared/models}, or the folder in -Drt.models). */
    static Stream<Path> sharedModels() throws IOException {
        Path folder = Path.of(System.getProperty("rt.models", "../shared/models"));
        if (!Files.isDirectory(folder)) return Stream.of((Path) null);
        List<Path> models;
        try (Stream<Path> s = Files.list(folder)) {
            models = s.filter(f -> f.toString().endsWith(".obj")).sorted().toList();
        }
        return models.isEmpty() ? Stream.of((Path) null) : models.stream();
    }

    @ParameterizedTest
    @MethodSource("sharedModels")
    void theSharedModelsAreStagedWell(Path model) {
        assumeTrue(model != null, "no ../shared/models beside the project (or -Drt.models)");
        StagedScenes.Run run = generate("obj", "--stage", model.toString());
        assertThat(run.err()).isEmpty();
        assertStagedWell(run.rts());
    }
}
