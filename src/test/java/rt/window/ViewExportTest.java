package rt.window;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import rt.math.Vec3;
import rt.parse.ReadResult;
import rt.parse.SceneReader;
import rt.render.Image;
import rt.scene.Camera;

class ViewExportTest {
    @Test
    void numbersArePlainDecimalsTheReaderTakes() {
        assertThat(ViewExport.number(1.5)).isEqualTo("1.5");
        assertThat(ViewExport.number(-0.0000001)).isEqualTo("0");
        assertThat(ViewExport.number(1e-7 * 5e6)).isEqualTo("0.5");
        assertThat(ViewExport.number(12345678.25)).isEqualTo("12345678.25");
        assertThat(ViewExport.number(1.0 / 3)).isEqualTo("0.333333");
    }

    @Test
    void sceneLinesAppendedToAnySceneRestoreTheView() throws IOException {
        Navigation nav = new Navigation(Camera.looking(new Vec3(-10, 75, 60), new Vec3(1, -7.5, -6)).orElseThrow(), 4);
        nav.turn(20);
        nav.tilt(10);
        nav.forward(2);
        Camera view = nav.camera();
        // a scene with its own camera and an rv shift still in force at its end
        String scene = "vv 0 0 0 0 0 -1\ncc 0\nvv 1 2 3 1 0 0\nss 1\nrv 7\nvv 0 0 5 1 0 0\nss 7\n";
        ReadResult r = SceneReader.read(new java.io.ByteArrayInputStream(
                (scene + ViewExport.sceneLines(view)).getBytes(java.nio.charset.StandardCharsets.US_ASCII)));
        assertThat(r.diagnostics()).isEmpty();
        Camera back = r.scene().camera();
        assertThat(back.eye().minus(view.eye()).maxAbs()).isLessThan(1e-6);
        assertThat(back.w().minus(view.w()).maxAbs()).isLessThan(1e-6);
        assertThat(back.u().minus(view.u()).maxAbs()).isLessThan(1e-6);
    }

    @Test
    void filesAreNumberedFromOneSkippingThoseTaken(@TempDir Path dir) throws IOException {
        assertThat(ViewExport.nextFreeFile(dir)).isEqualTo(dir.resolve("rt-view-1.png"));
        Files.createFile(dir.resolve("rt-view-1.png"));
        Files.createFile(dir.resolve("rt-view-2.png"));
        assertThat(ViewExport.nextFreeFile(dir)).isEqualTo(dir.resolve("rt-view-3.png"));
    }

    @Test
    void resizeRepeatsEachCoarsePixelAsABlock() {
        Image coarse = new Image(2, 1, new int[] {0x111111, 0x222222});
        Image big = ViewExport.resize(coarse, 4, 2);
        assertThat(big.rgb()).containsExactly(0x111111, 0x111111, 0x222222, 0x222222, 0x111111, 0x111111, 0x222222, 0x222222);
        assertThat(ViewExport.resize(coarse, 2, 1)).isSameAs(coarse);
    }
}
