package rt.robust;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import rt.render.Image;
import rt.render.Mode;

/**
 * The shadow terminator of smooth meshes (RTS-SPEC §3, precise mode): a convex mesh with
 * corner normals cannot shadow itself where its smooth normal faces the light, so in precise
 * mode its picture with shadows on must be the picture with shadows off, at any tessellation,
 * light direction and transform. (Shadow rays from the flat facets would hit the neighbouring
 * facets near the light's edge, where the smooth normal still faces the light.) Reference
 * mode keeps the spec's rule, facets and all; its figures are printed for comparison.
 */
class TerminatorTest {
    static final int SIZE = 128;

    record Mesh(String name, Meshes.Mesh mesh) {}

    static final List<Mesh> MESHES = List.of(new Mesh("icosphere 80", Meshes.icosphere(1)),
            new Mesh("icosphere 320", Meshes.icosphere(2)), new Mesh("uv sphere 784", Meshes.uvSphere(15, 28)),
            new Mesh("icosphere 1280", Meshes.icosphere(3)), new Mesh("icosphere 5120", Meshes.icosphere(4)));
    /** Where the light is, seen from the camera on +z: to the side, behind and above, nearly behind, a sun at a grazing angle. */
    static final String[] LIGHTS = {"vv 4 1 1 0 0 0\npl 1 1\n", "vv -2 3 -3 0 0 0\npl 1 1\n", "vv 0.5 0.2 -4 0 0 0\npl 1 1\n",
        "vv 0 0 0 -1 -0.15 0.2\ndl 1 1\n"};
    /** How the mesh is placed: as it is; under a non-uniform, sheared CMT; as a rotated, stretched instance of a model. */
    static final String[] PLACEMENTS = {"", "hx 1.3 0.4 0 0 0 0.7 0 0 0.2 0 1.1 0\n", "instance"};

    static String scene(Meshes.Mesh m, String light, String placement, boolean shadows) {
        StringBuilder sb = new StringBuilder();
        sb.append("se d s ").append(shadows ? "a" : "x").append(" 0 0.2\n");
        sb.append("vv 0 0 4 0 0 -1\ncc 0\n").append(light);
        sb.append("am 0.1 0.1 0.1\ndm 0.8 0.7 0.6\nsm 0.3 0.3 0.3 16\n");
        if (placement.equals("instance")) {
            sb.append("so ball\n").append(Meshes.rts(m, 1, 0, 0, 0, 2, true)).append("eo h\n");
            sb.append("rx 30 -20 10\nhx 1 0 0 0 0 0.6 0 0 0 0 1.4 0\nio ball\n");
        } else {
            sb.append(placement).append(Meshes.rts(m, 1, 0, 0, 0, 2, true));
        }
        return sb.toString();
    }

    /** [pixels that differ, pixels more than 8 levels darker with shadows on, pixels of the mesh]. */
    static int[] compare(Image on, Image off) {
        int differ = 0, dark = 0, covered = 0;
        for (int i = 0; i < on.rgb().length; i++) {
            int a = on.rgb()[i], b = off.rgb()[i];
            if (b != 0) covered++;
            if (a == b) continue;
            differ++;
            int worst = 0;
            for (int s = 0; s < 24; s += 8) worst = Math.max(worst, ((b >> s) & 0xFF) - ((a >> s) & 0xFF));
            if (worst > 8) dark++;
        }
        return new int[] {differ, dark, covered};
    }

    @Test
    void aConvexSmoothMeshDoesNotShadowItselfInPreciseMode() {
        List<String> failures = new ArrayList<>();
        long[] total = new long[6];
        for (Mesh mesh : MESHES) {
            long[] row = new long[6];
            for (String light : LIGHTS) {
                for (String placement : PLACEMENTS) {
                    for (Mode mode : Mode.values()) {
                        if (mode == Mode.REFERENCE && !placement.isEmpty()) continue; // printed for comparison only
                        Image on = Scenes.render(Scenes.read(scene(mesh.mesh(), light, placement, true)), mode, SIZE, 2);
                        Image off = Scenes.render(Scenes.read(scene(mesh.mesh(), light, placement, false)), mode, SIZE, 2);
                        int[] c = compare(on, off);
                        int k = mode == Mode.PRECISE ? 3 : 0;
                        row[k] += c[0];
                        row[k + 1] += c[1];
                        row[k + 2] += c[2];
                        if (mode == Mode.PRECISE && c[0] > 0) {
                            failures.add(String.format(Locale.ROOT, "%s, light %s, placement '%s': %d pixels differ (%d by > 8 levels)",
                                    mesh.name(), light.replace('\n', ' ').trim(), placement.trim(), c[0], c[1]));
                        }
                    }
                }
            }
            System.out.printf(Locale.ROOT, "terminator, %s: reference %d px differ (%d > 8 levels darker) of %d; "
                    + "precise %d (%d) of %d%n", mesh.name(), row[0], row[1], row[2], row[3], row[4], row[5]);
            for (int i = 0; i < 6; i++) total[i] += row[i];
        }
        System.out.printf(Locale.ROOT, "terminator, all: reference %d (%d) of %d mesh pixels; precise %d (%d) of %d%n",
                total[0], total[1], total[2], total[3], total[4], total[5]);
        failures.forEach(System.out::println);
        assertThat(failures).isEmpty();
    }

    /** The colour of a pixel lit by ambient light only in the scenes below: 0.1 → level 26 in every channel. */
    static final int AMBIENT = 0x1a1a1a;
    /** The radius of the pebble on the smooth sphere, touching it at (0, 1, 0). */
    static final double PEBBLE = 0.35;

    /**
     * Real shadows on smooth meshes stay. (1) A bowl, the lower half of a smooth sphere mesh
     * seen from above, lit from the side: its rim shadows the inside, where the surface is
     * concave and P' = P. (2) A pebble, a sphere touching a smooth sphere mesh from above, the
     * light straight down: it shadows the disc beneath it, right up to the contact. Pixels are
     * classified on the exact unit sphere (the mesh lies within 0.005 of it); pixels near a
     * shadow's edge or the rim, or where the light grazes the surface, are not judged.
     */
    @Test
    void realShadowsOnASmoothMeshStay() {
        Meshes.Mesh uv = Meshes.uvSphere(16, 32);
        StringBuilder bowl = new StringBuilder();
        for (int i = 0; i < uv.vertexCount(); i++) {
            double x = uv.v()[3 * i], y = uv.v()[3 * i + 1], z = uv.v()[3 * i + 2];
            bowl.append("vv ").append(x).append(' ').append(y).append(' ').append(z).append(' ')
                    .append(x).append(' ').append(y).append(' ').append(z).append('\n');
        }
        int triangles = 0;
        for (int i = 0; i < uv.t().length; i += 3) {
            int a = uv.t()[i], b = uv.t()[i + 1], c = uv.t()[i + 2];
            if (uv.v()[3 * a + 1] > 1e-9 || uv.v()[3 * b + 1] > 1e-9 || uv.v()[3 * c + 1] > 1e-9) continue;
            bowl.append("ts ").append(a + 2).append(' ').append(b + 2).append(' ').append(c + 2).append('\n');
            triangles++;
        }
        assertThat(triangles).isGreaterThan(400);
        double[] bowlLight = Scenes.unit(new double[] {1, 1.2, 0.3}), eye = {0, 3, 0.4};
        String bowlScene = "se d x a 0 1\nvv 0 3 0.4 0 -1 -0.13\ncc 0\nvv 0 0 0 " + -bowlLight[0] + " " + -bowlLight[1] + " "
                + -bowlLight[2] + "\ndl 1 1\nam 0.1 0.1 0.1\ndm 0.8 0.8 0.8\n" + bowl;
        double[] pebbleEye = {0, 1.6, 2.6};
        String pebbleScene = "se d x a 0 1\nvv 0 1.6 2.6 0 -0.55 -2.6\ncc 0\nvv 0 0 0 0 -1 0\ndl 1 1\nam 0.1 0.1 0.1\n"
                + "dm 0.8 0.8 0.8\n" + Meshes.rts(Meshes.icosphere(3), 1, 0, 0, 0, 2, true) + "vv 0 " + (1 + PEBBLE) + " 0 "
                + PEBBLE + " 0 0\nss " + (2 + Meshes.icosphere(3).vertexCount()) + "\n";
        for (Mode mode : Mode.values()) {
            int[] bowlCounts = judge(Scenes.read(bowlScene), mode, eye, bowlLight, true);
            int[] pebbleCounts = judge(Scenes.read(pebbleScene), mode, pebbleEye, new double[] {0, 1, 0}, false);
            System.out.printf(Locale.ROOT, "real shadows on smooth meshes, %s: bowl %d shadowed + %d lit pixels right, "
                    + "pebble %d + %d%n", mode, bowlCounts[0], bowlCounts[1], pebbleCounts[0], pebbleCounts[1]);
            for (int n : new int[] {bowlCounts[0], bowlCounts[1], pebbleCounts[0], pebbleCounts[1]}) assertThat(n).isGreaterThan(100);
        }
    }

    /**
     * Renders and checks every judged pixel: ambient only where the unit-sphere model says
     * the light is blocked, brighter where it is not. {@code bowl}: the open lower half seen
     * from inside; else the whole sphere with the pebble on top.
     * Returns {shadowed, lit} pixels judged.
     */
    static int[] judge(rt.scene.Scene scene, Mode mode, double[] eye, double[] l, boolean bowl) {
        Image img = Scenes.render(scene, mode, SIZE, 2);
        int shadowed = 0, lit = 0;
        for (int y = 0; y < SIZE; y++) {
            for (int x = 0; x < SIZE; x++) {
                double[] d = Scenes.unit(Scenes.pixelDirection(scene.camera(), x, y, SIZE, SIZE));
                double b = Scenes.dot(eye, d), c = Scenes.dot(eye, eye) - 1, disc = b * b - c;
                if (disc < 0.01) continue; // misses the sphere, or grazes it
                double t0 = -b - Math.sqrt(disc), t1 = -b + Math.sqrt(disc);
                double[] near = Scenes.add(eye, t0, d), far = Scenes.add(eye, t1, d), p;
                boolean blocked;
                if (bowl) {
                    if (near[1] < 0.05 || far[1] > -0.05) continue; // the outside, the rim, or past the bowl
                    p = far;
                    // the inside's normal is −p; where the light grazes it, the segment to the light
                    // runs so close to the sphere that the facets, not the sphere, decide
                    double nl = -Scenes.dot(p, l);
                    if (nl < 0.2) continue;
                    double[] exit = Scenes.add(p, -2 * Scenes.dot(p, l), l); // where p + t·l leaves the sphere
                    if (Math.abs(exit[1]) < 0.05) continue;
                    blocked = exit[1] < 0;
                } else {
                    p = near;
                    double[] e = {eye[0], eye[1] - 1 - PEBBLE, eye[2]}; // the eye seen from the pebble's centre
                    double pb = Scenes.dot(e, d), pd = pb * pb - (Scenes.dot(e, e) - PEBBLE * PEBBLE);
                    if (pd > -0.01) continue; // the pebble is in front, or nearly
                    double rho = Math.hypot(p[0], p[2]);
                    if (p[1] < 0.3 || Math.abs(rho - PEBBLE) < 0.01) continue;
                    blocked = rho < PEBBLE;
                }
                int got = img.get(x, y);
                if (blocked) {
                    assertThat(got).as("%s %s pixel (%d, %d) is in shadow", mode, bowl ? "bowl" : "pebble", x, y).isEqualTo(AMBIENT);
                    shadowed++;
                } else {
                    assertThat(got & 0xFF).as("%s %s pixel (%d, %d) is lit", mode, bowl ? "bowl" : "pebble", x, y)
                            .isGreaterThan(AMBIENT & 0xFF);
                    lit++;
                }
            }
        }
        return new int[] {shadowed, lit};
    }
}
