package rt.window;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import rt.render.Image;
import rt.render.RenderOptions;
import rt.render.Renderer;
import rt.scene.Scene;
import rt.window.ProgressiveRenderer.Frame;
import rt.window.ProgressiveRenderer.Stage;
import rt.window.ProgressiveRenderer.View;

class ProgressiveRendererTest {
    static final String BALL = """
            vv 0 0 -5 1 0 0
            ss 0
            vv 10 10 0 0 0 0
            pl 1 0.8
            """;

    @Test
    void defaultStagesGoCoarseToFullThenUpInSamples() {
        assertThat(ProgressiveRenderer.defaultStages(1)).containsExactly(
                new Stage(8, 1), new Stage(4, 1), new Stage(1, 1), new Stage(1, 4), new Stage(1, 16));
        assertThat(ProgressiveRenderer.defaultStages(20)).endsWith(new Stage(1, 16), new Stage(1, 20));
        assertThat(ProgressiveRenderer.defaultStages(64)).endsWith(new Stage(1, 4), new Stage(1, 16), new Stage(1, 64));
        assertThat(ProgressiveRenderer.defaultStages(1).stream().map(Stage::label))
                .containsExactly("coarse", "1/4", "full", "4 spp", "16 spp");
    }

    @Test
    void everyStageArrivesInOrderAtItsSizeAndTheFullStageIsTheOrdinaryRender() throws Exception {
        Scene scene = SceneExtentTest.scene(BALL);
        Renderer renderer = new Renderer(scene, RenderOptions.defaults().withThreads(2));
        BlockingQueue<Frame> frames = new LinkedBlockingQueue<>();
        try (ProgressiveRenderer p = new ProgressiveRenderer(ProgressiveRenderer.defaultStages(1), frames::add)) {
            p.request(new View(renderer, 1, scene.camera(), 60, 45));
            List<Frame> got = take(frames, 5);
            assertThat(got).extracting(f -> f.stage().label()).containsExactly("coarse", "1/4", "full", "4 spp", "16 spp");
            assertThat(got).extracting(f -> f.image().width() + "x" + f.image().height())
                    .containsExactly("8x6", "15x12", "60x45", "60x45", "60x45");
            assertThat(got).extracting(Frame::last).containsExactly(false, false, false, false, true);
            assertThat(got).allMatch(f -> f.width() == 60 && f.height() == 45 && p.isCurrent(f));
            Image direct = renderer.render(scene.camera(), 60, 45, 1, () -> false, t -> {});
            assertThat(got.get(2).image().rgb()).isEqualTo(direct.rgb());
            assertThat(got.get(4).image().rgb()).isNotEqualTo(direct.rgb()); // 16 samples smooth the sphere's edge
        }
    }

    @Test
    void aNewRequestAbandonsTheOldOneWhichDeliversNothingMore() throws Exception {
        Scene scene = SceneExtentTest.scene(BALL);
        Renderer renderer = new Renderer(scene, RenderOptions.defaults().withThreads(2));
        // the last stage is slow enough that the second request comes while the first is in it
        List<Stage> stages = List.of(new Stage(8, 1), new Stage(1, 1), new Stage(1, 256));
        BlockingQueue<Frame> frames = new LinkedBlockingQueue<>();
        try (ProgressiveRenderer p = new ProgressiveRenderer(stages, frames::add)) {
            p.request(new View(renderer, 1, scene.camera(), 200, 200));
            List<Frame> first = take(frames, 2);
            assertThat(first).allMatch(f -> f.generation() == first.get(0).generation());
            p.request(new View(renderer, 1, scene.camera(), 100, 100));
            List<Frame> all = new ArrayList<>();
            for (Frame f; (f = frames.poll(60, TimeUnit.SECONDS)) != null; ) {
                all.add(f);
                if (f.last() && f.width() == 100) break;
            }
            assertThat(all).isNotEmpty().allMatch(f -> f.width() == 100); // nothing more of the 200×200 view
            assertThat(all).extracting(f -> f.stage().samples()).containsExactly(1, 1, 256);
            assertThat(p.isCurrent(first.get(0))).isFalse();
            assertThat(frames.poll(200, TimeUnit.MILLISECONDS)).isNull();
        }
    }

    @Test
    void afterCloseNothingIsRendered() throws Exception {
        Scene scene = SceneExtentTest.scene(BALL);
        BlockingQueue<Frame> frames = new LinkedBlockingQueue<>();
        ProgressiveRenderer p = new ProgressiveRenderer(ProgressiveRenderer.defaultStages(1), frames::add);
        p.close();
        p.request(new View(new Renderer(scene, RenderOptions.defaults()), 1, scene.camera(), 32, 32));
        assertThat(frames.poll(300, TimeUnit.MILLISECONDS)).isNull();
    }

    static List<Frame> take(BlockingQueue<Frame> q, int n) throws InterruptedException {
        List<Frame> out = new ArrayList<>();
        while (out.size() < n) {
            Frame f = q.poll(60, TimeUnit.SECONDS);
            assertThat(f).as("frame %d of %d", out.size() + 1, n).isNotNull();
            out.add(f);
        }
        return out;
    }
}
