package rt.window;

import java.awt.event.ActionEvent;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import javax.swing.AbstractAction;
import javax.swing.InputMap;
import javax.swing.JComponent;
import javax.swing.KeyStroke;

/** The window's keys (the table in docs/window.md), bound on the view for the whole window. */
final class KeyBindings {
    private KeyBindings() {}

    static void install(JComponent view, ViewWindow w) {
        Navigation nav = w.navigation();
        double turn = Navigation.TURN_DEGREES;
        bind(view, "turn-left", () -> w.navigate(() -> nav.turn(-turn)), KeyEvent.VK_LEFT, KeyEvent.VK_KP_LEFT);
        bind(view, "turn-right", () -> w.navigate(() -> nav.turn(turn)), KeyEvent.VK_RIGHT, KeyEvent.VK_KP_RIGHT);
        bind(view, "look-up", () -> w.navigate(() -> nav.tilt(turn)), KeyEvent.VK_UP, KeyEvent.VK_KP_UP);
        bind(view, "look-down", () -> w.navigate(() -> nav.tilt(-turn)), KeyEvent.VK_DOWN, KeyEvent.VK_KP_DOWN);
        bind(view, "forward", () -> w.navigate(() -> nav.forward(1)), KeyEvent.VK_W, KeyEvent.VK_PAGE_UP);
        bind(view, "back", () -> w.navigate(() -> nav.forward(-1)), KeyEvent.VK_S, KeyEvent.VK_PAGE_DOWN);
        bind(view, "left", () -> w.navigate(() -> nav.strafe(-1)), KeyEvent.VK_A);
        bind(view, "right", () -> w.navigate(() -> nav.strafe(1)), KeyEvent.VK_D);
        bind(view, "reset", () -> w.navigate(nav::reset), KeyEvent.VK_R);
        bind(view, "faster", () -> w.changeStep(nav::faster), KeyEvent.VK_PLUS, KeyEvent.VK_EQUALS, KeyEvent.VK_ADD);
        bind(view, "slower", () -> w.changeStep(nav::slower), KeyEvent.VK_MINUS, KeyEvent.VK_SUBTRACT);
        bind(view, "quit", w::close, KeyEvent.VK_ESCAPE, KeyEvent.VK_Q);
        InputMap in = view.getInputMap(JComponent.WHEN_IN_FOCUSED_WINDOW);
        in.put(KeyStroke.getKeyStroke(KeyEvent.VK_S, InputEvent.CTRL_DOWN_MASK), "save");
        // '+' is Shift+= on most layouts
        in.put(KeyStroke.getKeyStroke(KeyEvent.VK_EQUALS, InputEvent.SHIFT_DOWN_MASK), "faster");
        view.getActionMap().put("save", action(w::save));
    }

    private static void bind(JComponent view, String name, Runnable r, int... keys) {
        InputMap in = view.getInputMap(JComponent.WHEN_IN_FOCUSED_WINDOW);
        for (int k : keys) in.put(KeyStroke.getKeyStroke(k, 0), name);
        view.getActionMap().put(name, action(r));
    }

    private static AbstractAction action(Runnable r) {
        return new AbstractAction() {
            @Override
            public void actionPerformed(ActionEvent e) { r.run(); }
        };
    }
}
