package rt.tools;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.util.HashMap;
import java.util.Map;
import org.junit.jupiter.api.Test;
import rt.accel.SceneGeometry;
import rt.parse.ReadResult;
import rt.parse.SceneReader;
import rt.scene.Triangles;
import rt.scene.Vertices;

class GeneratorsTest {
    static String generate(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        int rc = Generate.run(args, new PrintStream(out), new PrintStream(err));
        assertThat(rc).as(err.toString()).isZero();
        return out.toString(StandardCharsets.US_ASCII);
    }

    static ReadResult read(String text) {
        ReadResult r = SceneReader.read(text);
        assertThat(r.diagnostics()).isEmpty();
        return r;
    }

    @Test
    void checkerboardHasTwoTrianglesPerSquare() {
        SceneGeometry g = SceneGeometry.of(read(generate("checkerboard", "7")).scene());
        assertThat(g.placedTriangleCount()).isEqualTo(2 * 7 * 7);
        assertThat(g.sphereCount()).isEqualTo(1);
    }

    @Test
    void nestedPlacesFanoutToTheDepthLeavesFromLinesGrowingWithTheDepth() {
        String text = generate("nested", "4", "3", "sphere", "7");
        SceneGeometry g = SceneGeometry.of(read(text).scene());
        assertThat(g.placedSphereCount()).isEqualTo(81);
        assertThat(g.planeCount()).isEqualTo(1);
        assertThat(generate("nested", "4", "3", "sphere", "7")).isEqualTo(text); // the seed decides it
        String deep = generate("nested", "24", "10", "triangle");
        assertThat(deep.lines().count()).isLessThan(1400);
        SceneGeometry d = SceneGeometry.of(read(deep).scene());
        assertThat(d.storedTriangleCount()).isEqualTo(1);
        assertThat(d.placedTriangleCount()).isEqualTo(Long.MAX_VALUE);
        assertThat(SceneGeometry.of(read(generate("nested", "24", "10", "none")).scene()).placedSphereCount()).isZero();
    }

    @Test
    void nestedNamesABadLeaf() {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        assertThat(Generate.run(new String[] {"nested", "3", "2", "cube"}, new PrintStream(out), new PrintStream(err))).isEqualTo(2);
        assertThat(err.toString()).contains("LEAF is none, sphere or triangle, not 'cube'");
    }

    @Test
    void tessellatedSphereIsClosedWithTrueNormals() {
        ReadResult r = read(generate("sphere", "5000"));
        assertThat(r.scene().root().triangles()).hasSize(1);
        Triangles triangles = r.scene().root().triangles().get(0);
        assertThat(triangles.count()).isBetween(4000, 6000);
        Vertices v = r.scene().vertices();
        Map<Long, Integer> edges = new HashMap<>();
        for (int t = 0; t < triangles.count(); t++) {
            int[] c = {triangles.corner(t, 0), triangles.corner(t, 1), triangles.corner(t, 2)};
            for (int k = 0; k < 3; k++) {
                int p = c[k], q = c[(k + 1) % 3];
                edges.merge(((long) Math.min(p, q) << 32) | Math.max(p, q), 1, Integer::sum);
                // on the unit sphere, the normal is the position
                assertThat(v.position(p).length()).isCloseTo(1, org.assertj.core.api.Assertions.within(1e-5));
                assertThat(v.direction(p).minus(v.position(p)).length()).isLessThan(1e-5);
            }
            // wound outwards: the facet normal points away from the centre
            var a = v.position(c[0]);
            assertThat(v.position(c[1]).minus(a).cross(v.position(c[2]).minus(a)).dot(a)).isPositive();
        }
        assertThat(edges.values()).allMatch(n -> n == 2); // closed: every edge shared by exactly two triangles
    }

    @Test
    void randomScenesDependOnlyOnTheSeed() {
        assertThat(generate("spheres", "50", "3")).isEqualTo(generate("spheres", "50", "3"));
        assertThat(generate("spheres", "50", "3")).isNotEqualTo(generate("spheres", "50", "4"));
        assertThat(SceneGeometry.of(read(generate("spheres", "50", "3")).scene()).sphereCount()).isEqualTo(50);
    }

    @Test
    void instanceGridSharesOneMesh() {
        SceneGeometry g = SceneGeometry.of(read(generate("instances", "5", "200", "1")).scene());
        assertThat(g.instanceCount()).isEqualTo(25);
        assertThat(g.meshCount()).isEqualTo(1);
        assertThat(g.placedTriangleCount()).isEqualTo(25 * g.storedTriangleCount());
    }

    @Test
    void badArgumentsAreUsageErrors() {
        PrintStream nul = new PrintStream(new ByteArrayOutputStream());
        assertThat(Generate.run(new String[] {"checkerboard", "x"}, nul, nul)).isEqualTo(2);
        assertThat(Generate.run(new String[] {"teapot", "3"}, nul, nul)).isEqualTo(2);
        assertThat(Generate.run(new String[] {"sphere", "0"}, nul, nul)).isEqualTo(2);
    }

    @Test
    void fixedPointNumbersAreExactAndShort() {
        StringBuilder b = new StringBuilder();
        for (double d : new double[] {0, -0.5, 2, 1e-7, -1234.000001, 0.1}) {
            SceneText.appendFixed(b, d);
            b.append(' ');
        }
        assertThat(b.toString()).isEqualTo("0 -0.5 2 0 -1234.000001 0.1 ");
    }

    static String convert(String obj) throws IOException {
        return convert(obj, new Warnings(new PrintStream(new ByteArrayOutputStream())));
    }

    static String convert(String obj, Warnings warnings) throws IOException {
        ObjMesh m = ObjReader.read(new ByteArrayInputStream(obj.getBytes(StandardCharsets.UTF_8)), "test.obj", warnings);
        StringWriter w = new StringWriter();
        SceneText s = new SceneText(w);
        ObjToRts.write(new ObjModel(m, new rt.scene.Material[m.materialNames.size()]), "test.obj", s, warnings);
        s.flush();
        return w.toString();
    }

    static final String CUBE_QUADS = """
            v 0 0 0
            v 1 0 0
            v 1 1 0
            v 0 1 0
            v 0 0 1
            v 1 0 1
            v 1 1 1
            v 0 1 1
            f 1 4 3 2
            f 5 6 7 8
            f 1 2 6 5
            f 2 3 7 6
            f 3 4 8 7
            f 4 1 5 8
            """;

    @Test
    void objQuadsAreTriangulatedWithComputedVertexNormals() throws IOException {
        ReadResult r = read(convert(CUBE_QUADS));
        SceneGeometry g = SceneGeometry.of(r.scene());
        assertThat(g.placedTriangleCount()).isEqualTo(12);
        Vertices v = r.scene().vertices();
        assertThat(v.count()).isEqualTo(8);
        for (int i = 0; i < 8; i++) {
            // a cube corner's averaged normal points out along the diagonal from the centre
            var out = v.position(i).minus(new rt.math.Vec3(0.5, 0.5, 0.5)).normalized();
            assertThat(v.direction(i).length()).isCloseTo(1, org.assertj.core.api.Assertions.within(1e-5)); // 6 decimals
            assertThat(v.direction(i).dot(out)).isGreaterThan(0.5);
        }
    }

    @Test
    void objNormalsAndNegativeIndicesAreKept() throws IOException {
        String obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nf -3/1/1 -2/1/1 -1/1/1\nf 1//1 2//1 3//1 9//1\n";
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        ReadResult r = read(convert(obj, new Warnings(new PrintStream(err))));
        assertThat(r.scene().root().triangleCount()).isEqualTo(1);
        assertThat(err.toString()).contains("test.obj:7: warning: f: corner '9//1' refers to a vertex not defined (9; 3 so far)");
        assertThat(r.scene().vertices().direction(0)).isEqualTo(new rt.math.Vec3(0, 0, 1));
    }
}
