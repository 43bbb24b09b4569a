package rt.window;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeFalse;
import static rt.window.ViewWindowTest.onEdt;

import java.awt.Dimension;
import java.awt.GraphicsEnvironment;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JPanel;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

/** Panels below and beside the view make room for themselves (the window grows around them): the view keeps its size. Needs a display. */
class WindowLayoutTest {
    private JFrame frame;

    @AfterEach
    void close() {
        if (frame != null) ViewWindow.onEventThread(frame::dispose);
    }

    @Test
    void panelsBelowAndBesideGrowTheWindowAndLeaveTheViewItsSize() {
        assumeFalse(GraphicsEnvironment.isHeadless(), "no display: run under Xvfb (DISPLAY set)");
        JPanel view = new JPanel();
        WindowLayout[] layout = new WindowLayout[1];
        ViewWindow.onEventThread(() -> {
            frame = new JFrame("layout");
            view.setPreferredSize(new Dimension(200, 150));
            layout[0] = new WindowLayout(frame, view);
            frame.pack();
            frame.setVisible(true);
        });
        Dimension alone = onEdt(() -> frame.getContentPane().getSize());
        JLabel below = new JLabel("below"), beside = new JLabel("beside the picture");
        beside.setPreferredSize(new Dimension(120, 10));
        // one resize at a time, each confirmed before the next (see settle)
        ViewWindow.onEventThread(() -> layout[0].setBelow(below));
        settle(() -> frame.getContentPane().getHeight() > alone.height);
        ViewWindow.onEventThread(() -> layout[0].setBeside(beside));
        settle(() -> frame.getContentPane().getWidth() == alone.width + 120 && view.getSize().equals(new Dimension(200, 150)));
        assertThat(onEdt(() -> frame.getContentPane().getWidth())).isEqualTo(alone.width + 120);
        assertThat(onEdt(() -> view.getSize())).isEqualTo(new Dimension(200, 150));
        assertThat(onEdt(() -> frame.getContentPane().getHeight())).isGreaterThan(alone.height);
        assertThat(onEdt(() -> below.getWidth())).isEqualTo(320);
        ViewWindow.onEventThread(() -> layout[0].setBeside(null));
        settle(() -> frame.getContentPane().getWidth() == alone.width);
        ViewWindow.onEventThread(() -> layout[0].setBelow(null));
        // the content pane can reach its old size a layout pass before the view gives back the
        // panel's rows (seen once: 200×165 for a moment), so wait for both
        settle(() -> frame.getContentPane().getSize().equals(alone) && view.getSize().equals(new Dimension(200, 150)));
        assertThat(onEdt(() -> frame.getContentPane().getSize())).isEqualTo(alone);
        assertThat(onEdt(() -> view.getSize())).isEqualTo(new Dimension(200, 150));
        assertThat(onEdt(() -> layout[0].below() == null && layout[0].beside() == null)).isTrue();
    }

    /**
     * Waits (up to 10 s) for the window to reach a size: the X server confirms each resize
     * later, and without a window manager a late confirmation of an earlier one can undo the
     * latest on the Java side, for good (seen once in CI: the window left at the width of the
     * resize before the last two, when both panels were taken away in one go). So the test
     * resizes once at a time, each confirmed before the next.
     */
    private static void settle(java.util.function.Supplier<Boolean> reached) {
        long end = System.nanoTime() + 10_000_000_000L;
        while (!onEdt(reached) && System.nanoTime() < end) {
            try {
                Thread.sleep(10);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
        }
        ViewWindow.onEventThread(() -> {}); // and the layout that follows
    }
}
