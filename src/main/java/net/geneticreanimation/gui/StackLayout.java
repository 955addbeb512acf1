package net.geneticreanimation.gui;

import java.awt.Component;
import java.awt.Container;
import java.awt.Dimension;
import java.awt.Insets;
import java.awt.LayoutManager;

/**
 * Two components one above the other: the top one as tall as it wants, unless that would leave
 * the bottom one less than its minimum height (then the top one, a scroll pane, scrolls), the
 * bottom one the rest. The settings above the generation list: the list never shrinks to a row
 * or two at the window's minimum size. Stateless.
 */
final class StackLayout implements LayoutManager {
    @Override
    public void addLayoutComponent(String name, Component comp) {
    }

    @Override
    public void removeLayoutComponent(Component comp) {
    }

    @Override
    public Dimension preferredLayoutSize(Container parent) {
        Dimension top = parent.getComponent(0).getPreferredSize();
        Dimension bottom = parent.getComponent(1).getPreferredSize();
        Insets in = parent.getInsets();
        return new Dimension(Math.max(top.width, bottom.width) + in.left + in.right,
                top.height + bottom.height + in.top + in.bottom);
    }

    @Override
    public Dimension minimumLayoutSize(Container parent) {
        Dimension top = parent.getComponent(0).getMinimumSize();
        Dimension bottom = parent.getComponent(1).getMinimumSize();
        Insets in = parent.getInsets();
        return new Dimension(Math.max(top.width, bottom.width) + in.left + in.right,
                top.height + bottom.height + in.top + in.bottom);
    }

    @Override
    public void layoutContainer(Container parent) {
        Component top = parent.getComponent(0);
        Component bottom = parent.getComponent(1);
        Insets in = parent.getInsets();
        int width = parent.getWidth() - in.left - in.right;
        int height = parent.getHeight() - in.top - in.bottom;
        int topHeight = Math.max(0, Math.min(top.getPreferredSize().height, height - bottom.getMinimumSize().height));
        top.setBounds(in.left, in.top, width, topHeight);
        bottom.setBounds(in.left, in.top + topHeight, width, height - topHeight);
    }
}
