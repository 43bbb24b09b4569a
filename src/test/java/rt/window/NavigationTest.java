package rt.window;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import rt.math.Vec3;
import rt.scene.Camera;

class NavigationTest {
    private static final double EPS = 1e-12;
    /** The reference scenes' camera: eye (−10, 75, 60) looking along (1, −7.5, −6). */
    private static final Camera SCENE = Camera.looking(new Vec3(-10, 75, 60), new Vec3(1, -7.5, -6)).orElseThrow();

    @Test
    void startsExactlyAtTheSceneCamera() {
        assertThat(new Navigation(SCENE, 2).camera()).isEqualTo(SCENE);
    }

    @Test
    void turningByZeroKeepsTheView() {
        Navigation nav = new Navigation(SCENE, 2);
        nav.turn(0);
        assertClose(nav.camera().direction(), SCENE.direction());
        assertClose(nav.camera().u(), SCENE.u());
        assertClose(nav.camera().eye(), SCENE.eye());
    }

    @Test
    void turningRightSwingsTheViewTowardsTheRightVector() {
        Navigation nav = new Navigation(Camera.DEFAULT, 1);
        nav.turn(90);
        assertClose(nav.camera().direction(), new Vec3(1, 0, 0));
        nav.turn(-180);
        assertClose(nav.camera().direction(), new Vec3(-1, 0, 0));
    }

    @Test
    void turningKeepsPitchAndEye() {
        Navigation nav = new Navigation(SCENE, 2);
        double pitch = nav.pitchDegrees();
        nav.turn(37);
        assertThat(nav.pitchDegrees()).isCloseTo(pitch, within(EPS));
        assertThat(nav.camera().direction().y()).isCloseTo(SCENE.direction().y(), within(1e-12));
        assertThat(nav.camera().eye()).isEqualTo(SCENE.eye());
    }

    @Test
    void lookingUpIsClampedShortOfVertical() {
        Navigation nav = new Navigation(Camera.DEFAULT, 1);
        for (int i = 0; i < 40; i++) nav.tilt(Navigation.TURN_DEGREES);
        assertThat(nav.pitchDegrees()).isCloseTo(Navigation.MAX_PITCH, within(1e-9));
        assertThat(nav.camera().direction().y()).isCloseTo(Math.sin(Math.toRadians(89)), within(1e-12));
        for (int i = 0; i < 80; i++) nav.tilt(-Navigation.TURN_DEGREES);
        assertThat(nav.pitchDegrees()).isCloseTo(-Navigation.MAX_PITCH, within(1e-9));
        // the camera frame stays orthonormal at the limit
        Camera c = nav.camera();
        assertThat(c.u().dot(c.v())).isCloseTo(0, within(1e-12));
        assertThat(c.v().length()).isCloseTo(1, within(1e-12));
    }

    @Test
    void aSteeperSceneCameraMayOnlyTiltBackTowardsTheHorizon() {
        Camera steep = Camera.looking(Vec3.ZERO, new Vec3(0, -1, -0.001)).orElseThrow(); // ≈ 89.94° down
        Navigation nav = new Navigation(steep, 1);
        double start = nav.pitchDegrees();
        assertThat(start).isLessThan(-Navigation.MAX_PITCH);
        nav.tilt(-5);
        assertThat(nav.pitchDegrees()).isCloseTo(start, within(1e-9));
        nav.tilt(5);
        assertThat(nav.pitchDegrees()).isCloseTo(start + 5, within(1e-9));
    }

    @Test
    void forwardMovesAlongTheViewByTheStepAndBackUndoesIt() {
        Navigation nav = new Navigation(SCENE, 2.5);
        nav.forward(1);
        assertClose(nav.camera().eye(), SCENE.eye().plus(SCENE.direction().times(2.5)));
        assertClose(nav.camera().direction(), SCENE.direction());
        nav.forward(-1);
        assertClose(nav.camera().eye(), SCENE.eye());
    }

    @Test
    void strafingMovesAlongTheHorizontalRightVector() {
        Navigation nav = new Navigation(SCENE, 3);
        nav.strafe(1);
        Vec3 moved = nav.camera().eye().minus(SCENE.eye());
        assertClose(moved, SCENE.u().times(3));
        assertThat(moved.y()).isCloseTo(0, within(EPS));
        nav.strafe(-2);
        assertClose(nav.camera().eye(), SCENE.eye().minus(SCENE.u().times(3)));
    }

    @Test
    void stepDoublesAndHalves() {
        Navigation nav = new Navigation(SCENE, 4);
        nav.faster();
        assertThat(nav.step()).isEqualTo(8);
        nav.slower();
        nav.slower();
        assertThat(nav.step()).isEqualTo(2);
        nav.forward(1);
        assertThat(nav.camera().eye().minus(SCENE.eye()).length()).isCloseTo(2, within(1e-12));
    }

    @Test
    void resetRestoresTheSceneCameraExactlyAndKeepsTheStep() {
        Navigation nav = new Navigation(SCENE, 4);
        nav.turn(30);
        nav.tilt(20);
        nav.forward(3);
        nav.strafe(-2);
        nav.faster();
        assertThat(nav.camera()).isNotEqualTo(SCENE);
        nav.reset();
        assertThat(nav.camera()).isEqualTo(SCENE);
        assertThat(nav.step()).isEqualTo(8);
        // and moving on from there starts from the scene's heading
        nav.turn(0);
        assertClose(nav.camera().direction(), SCENE.direction());
    }

    @Test
    void rejectsANonPositiveStep() {
        assertThatThrownBy(() -> new Navigation(SCENE, 0)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new Navigation(SCENE, Double.NaN)).isInstanceOf(IllegalArgumentException.class);
    }

    private static void assertClose(Vec3 actual, Vec3 expected) {
        assertThat(actual.minus(expected).maxAbs()).as("%s vs %s", actual, expected).isLessThan(1e-9);
    }
}
