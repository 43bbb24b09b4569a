package rt.robust;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import rt.render.Image;
import rt.render.Mode;
import rt.scene.Camera;
import rt.scene.Scene;

/**
 * RTS-SPEC §5, no light leaks: a sphere of radius r resting on a plane, lit straight from
 * above by a directional light, shadows exactly the disc of radius r around the contact
 * point. The camera sits low and close (0.3r away, 0.01r up) so the plane is seen right up
 * to the contact; each pixel is classified analytically (in coordinates relative to the
 * contact point) and must show the plane's shadow colour inside the disc and its lit colour
 * outside. Reference mode follows its own rule (RTS-SPEC §3: occluders at t ≤ 0.001 are
 * ignored), so it is held to that rule: a point is in shadow iff the sphere's far side above
 * it is higher than 0.001.
 */
class ContactShadowTest {
    static final double[] RADII = {0.0001, 0.001, 0.01, 1, 100, 9999.9999};
    static final double[][] CONTACTS = {{0, 0, 0}, {9999.9999, -9999.9999, 9999.9999}, {-9999.9999, 9999.9999, 0.0001}};
    static final int SIZE = 64;
    /** Plane colours: ambient 0.1 alone (shadow), 0.1 + 0.8·1 (lit); round(255c) with halves up. */
    static final int SHADOW = 0x1a1a1a, LIT = 0xe6e6e6;

    @Test
    void aSphereOnAPlaneShadowsItRightUpToTheContact() {
        List<String> failures = new ArrayList<>();
        long checked = 0, nearContact = 0;
        for (Mode mode : Mode.values()) {
            for (double r : RADII) {
                for (double[] c : CONTACTS) {
                    Scene s = scene(r, c);
                    Image img = Scenes.render(s, mode, SIZE);
                    Camera cam = s.camera();
                    // the contact point and eye as the renderer has them, relative to each other
                    double[] m = {cam.eye().x() - c[0], cam.eye().y() - c[1], cam.eye().z() - c[2]};
                    int wrong = 0, near = 0, shadowPixels = 0;
                    for (int y = 0; y < SIZE; y++) {
                        for (int x = 0; x < SIZE; x++) {
                            double[] d = Scenes.pixelDirection(cam, x, y, SIZE, SIZE);
                            double dist = groundDistance(m, d, r);
                            if (Double.isNaN(dist) || Math.abs(dist / r - 1) < 1e-3) continue; // not the plane, or on the rim
                            boolean shadow = dist < r && (mode == Mode.PRECISE || r + Math.sqrt(r * r - dist * dist) > 0.001);
                            int want = shadow ? SHADOW : LIT;
                            checked++;
                            if (shadow) shadowPixels++;
                            if (dist < 0.25 * r) near++;
                            if (img.get(x, y) != want) wrong++;
                        }
                    }
                    nearContact += near;
                    assertThat(near).as("plane pixels within r/4 of the contact, r=%s", r).isGreaterThan(20);
                    if (wrong > 0) failures.add(String.format("%s r=%s contact=%s: %d plane pixels wrong (%d should be shadow)",
                            mode, r, java.util.Arrays.toString(c), wrong, shadowPixels));
                }
            }
        }
        System.out.printf("contact shadows: %d plane pixels checked (%d within r/4 of the contact), %d configurations wrong%n",
                checked, nearContact, failures.size());
        failures.forEach(System.out::println);
        assertThat(failures).isEmpty();
    }

    /**
     * Where the ray eye + t·d (eye at m relative to the contact) meets the plane y = 0, the
     * distance of that point from the contact; NaN if the ray meets the sphere (centre
     * (0, r, 0)) first or misses the plane.
     */
    static double groundDistance(double[] m, double[] d, double r) {
        if (!(d[1] < 0)) return Double.NaN;
        double tPlane = -m[1] / d[1];
        double[] f = {m[0], m[1] - r, m[2]};
        double a = Scenes.dot(d, d), b = Scenes.dot(f, d), cc = Scenes.dot(f, f) - r * r;
        double disc = b * b - a * cc;
        if (disc >= 0) {
            double tSphere = (-b - Math.sqrt(disc)) / a;
            if (tSphere > 0 && tSphere < tPlane * (1 + 1e-9)) return Double.NaN;
        }
        double gx = m[0] + tPlane * d[0], gz = m[2] + tPlane * d[2];
        return Math.sqrt(gx * gx + gz * gz);
    }

    static Scene scene(double r, double[] c) {
        double[] centre = {c[0], c[1] + r, c[2]};
        double[] eye = {c[0] + 0.12 * r, c[1] + 0.01 * r, c[2] + 0.3 * r};
        double[] view = {c[0] - eye[0], c[1] - eye[1], c[2] - eye[2]};
        return Scenes.read("se d x a 0 1\n" + Scenes.vv(eye, view) + "cc 0\n"
                + Scenes.vv(new double[3], new double[] {0, -1, 0}) + "dl 1 1\n"
                + "am 0.3 0.2 0.2\ndm 0.5 0.3 0.3\n" + Scenes.vv(centre, new double[] {r, 0, 0}) + "ss 2\n"
                + "am 0.1 0.1 0.1\ndm 0.8 0.8 0.8\nsm 0 0 0 1\n" + Scenes.vv(c, new double[] {0, 1, 0}) + "ps 3\n");
    }
}
