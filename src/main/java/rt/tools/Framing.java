package rt.tools;

import rt.math.Vec3;
import rt.scene.Camera;

/**
 * Places a camera that looks along a given direction so that a set of points fills the
 * frame up to a margin, at the spec's fixed 60° horizontal field of view.
 *
 * <p>In the camera's frame (u right, v up, f = −w forward) a point (a, b, c) is inside the
 * horizontal field of an eye at (A, B, C) when |a − A| ≤ T·(c − C), T = tan 30°. For all
 * points: A − T·C ≥ max(a − T·c) =: R and A + T·C ≤ min(a + T·c) =: L, so the nearest eye has
 * C = (L − R)/(2T), A = (L + R)/2, and the picture's left and right margins are equal. The
 * same with v and T·H/W gives a C for the vertical; the smaller (farther back) of the two is
 * taken, and the other direction stays centred with room to spare. Exact for the points
 * (the mesh's vertices), and so for the triangles between them, as the frustum is convex.
 */
final class Framing {
    /** tan(30°): half the horizontal field of view, which the spec fixes (image plane 1 wide at √3/2). */
    static final double TAN_HALF_FOV = 0.5 / Camera.FOCAL_DISTANCE;

    private Framing() {}

    /**
     * The eye for view direction {@code d}, so that the points {@code p[stride·i .. +2]}
     * fill the picture but a margin of {@code margin} (a fraction of the half-width or
     * half-height on each side) at aspect W/H = {@code widestAspect} and at every narrower one
     * (the vertical field grows as W/H shrinks; the horizontal one is fixed). The eye stays at
     * least {@code minDistance} behind the nearest point: points that are (nearly) one point in
     * the picture would otherwise put it on them.
     */
    static Vec3 eye(double[] p, int stride, int count, Vec3 d, double widestAspect, double margin, double minDistance) {
        Camera basis = Camera.looking(Vec3.ZERO, d).orElseThrow(() -> new IllegalArgumentException("vertical view"));
        Vec3 u = basis.u(), v = basis.v(), f = basis.direction().normalized();
        double th = TAN_HALF_FOV * (1 - margin), tv = th / widestAspect;
        double hr = Double.NEGATIVE_INFINITY, hl = Double.POSITIVE_INFINITY;
        double vr = Double.NEGATIVE_INFINITY, vl = Double.POSITIVE_INFINITY, nearest = Double.POSITIVE_INFINITY;
        for (int i = 0; i < count; i++) {
            double x = p[stride * i], y = p[stride * i + 1], z = p[stride * i + 2];
            double a = x * u.x() + y * u.y() + z * u.z();
            double b = x * v.x() + y * v.y() + z * v.z();
            double c = x * f.x() + y * f.y() + z * f.z();
            hr = Math.max(hr, a - th * c);
            hl = Math.min(hl, a + th * c);
            vr = Math.max(vr, b - tv * c);
            vl = Math.min(vl, b + tv * c);
            nearest = Math.min(nearest, c);
        }
        double back = Math.min(Math.min((hl - hr) / (2 * th), (vl - vr) / (2 * tv)), nearest - minDistance);
        return u.times((hl + hr) / 2).plus(v.times((vl + vr) / 2)).plus(f.times(back));
    }
}
