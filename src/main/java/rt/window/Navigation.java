package rt.window;

import rt.math.Vec3;
import rt.scene.Camera;

/**
 * The viewpoint a user steers through the scene, independent of any window: eye position,
 * heading (yaw about the world up axis +y) and pitch, turned into a spec camera by
 * {@link Camera#looking}. Not thread-safe; the window touches it from its event thread only.
 *
 * <p>Pitch stays within ±{@value #MAX_PITCH}° because the spec's u = d × (0,1,0) is undefined
 * for a vertical view. Yaw 0 looks down −z and grows turning right (towards +x).
 */
public final class Navigation {
    public static final double MAX_PITCH = 89;
    public static final double TURN_DEGREES = 5;

    private Camera start;
    private Vec3 eye;
    private double yaw, pitch, step;
    private Camera camera;

    /** @param moveStep the distance of one move; see {@link SceneExtent#defaultStep} */
    public Navigation(Camera start, double moveStep) {
        if (!(moveStep > 0) || !Double.isFinite(moveStep)) throw new IllegalArgumentException("move step must be positive");
        this.start = start;
        this.step = moveStep;
        reset();
    }

    /** The camera to render: exactly the scene's until the first move. */
    public Camera camera() { return camera; }

    public double step() { return step; }
    public double yawDegrees() { return Math.toDegrees(yaw); }
    public double pitchDegrees() { return Math.toDegrees(pitch); }

    /** Turns about +y; positive turns right. */
    public void turn(double degrees) {
        yaw += Math.toRadians(degrees);
        update();
    }

    /**
     * Tilts; positive looks up. Clamped to ±{@value #MAX_PITCH}°, except that a scene camera
     * steeper than that may only be tilted back towards the horizon.
     */
    public void tilt(double degrees) {
        double limit = Math.toRadians(MAX_PITCH);
        double next = pitch + Math.toRadians(degrees);
        pitch = Math.max(Math.min(-limit, pitch), Math.min(Math.max(limit, pitch), next));
        update();
    }

    /** Moves along the view direction (pitch included) by {@code steps} move steps; negative moves back. */
    public void forward(double steps) {
        eye = eye.plus(camera.direction().times(steps * step));
        update();
    }

    /** Moves sideways along the camera's u; positive moves right. */
    public void strafe(double steps) {
        eye = eye.plus(camera.u().times(steps * step));
        update();
    }

    public void faster() { step *= 2; }
    public void slower() { step /= 2; }

    /** Starts again from a new scene camera (the file's camera line changed) with a new move step. */
    public void restart(Camera newStart, double moveStep) {
        if (!(moveStep > 0) || !Double.isFinite(moveStep)) throw new IllegalArgumentException("move step must be positive");
        start = newStart;
        step = moveStep;
        reset();
    }

    /** Back to the scene's camera (the move step is kept). */
    public void reset() {
        eye = start.eye();
        Vec3 d = start.direction().normalized();
        yaw = Math.atan2(d.x(), -d.z());
        pitch = Math.asin(Math.max(-1, Math.min(1, d.y())));
        camera = start;
    }

    private void update() {
        double c = Math.cos(pitch);
        Vec3 d = new Vec3(c * Math.sin(yaw), Math.sin(pitch), -c * Math.cos(yaw));
        // |pitch| < 90° keeps d off the vertical, so the camera always exists
        camera = Camera.looking(eye, d).orElseThrow();
    }
}
