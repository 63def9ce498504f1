// The fleet map: the world (walls, doors, named points) drawn in world metres (y up), robots and alarms on top.
import {el} from './svg.js';

export class FleetMap {
  constructor(svg) {
    this.svg = svg;
    this.robots = new Map();
    this.size = [20, 12];
    this.layer = null;
  }

  async load() {
    try {
      const r = await fetch('world.json', {credentials: 'same-origin'});
      if (r.ok) this.drawWorld(await r.json());
      else this.drawWorld(null);
    } catch (e) {
      this.drawWorld(null);
    }
  }

  drawWorld(w) {
    this.svg.replaceChildren();
    this.size = (w && w.size) || [20, 12];
    const [W, H] = this.size;
    this.svg.setAttribute('viewBox', `-0.5 -0.5 ${W + 1} ${H + 1}`);
    // world y points up: flip once for the whole drawing
    const g = el('g', {transform: `translate(0 ${H}) scale(1 -1)`, id: 'world'}, this.svg);
    if (w) {
      for (const wall of w.walls || []) {
        if (wall.rect) {
          const [[x0, y0], [x1, y1]] = wall.rect;
          el('rect', {class: 'wall', x: Math.min(x0, x1), y: Math.min(y0, y1), width: Math.abs(x1 - x0),
            height: Math.abs(y1 - y0), fill: 'none'}, g);
        } else if (wall.segment) {
          const [[x0, y0], [x1, y1]] = wall.segment;
          el('line', {class: 'wall', x1: x0, y1: y0, x2: x1, y2: y1}, g);
        }
      }
      for (const d of w.doors || []) {
        const [x, y] = d.at;
        const half = (d.width || 0.7) / 2;
        // a door is a gap in the wall it sits on: horizontal unless a vertical wall passes through it
        const vertical = (w.walls || []).some(s => s.segment && s.segment[0][0] === x && s.segment[1][0] === x);
        el('line', {class: 'door', 'data-door': d.name, x1: vertical ? x : x - half, y1: vertical ? y - half : y,
          x2: vertical ? x : x + half, y2: vertical ? y + half : y}, g);
      }
      for (const p of w.points || []) {
        const [x, y] = p.at;
        el('circle', {class: 'point', cx: x, cy: y, r: 0.08}, g);
        el('text', {class: 'label', x: x + 0.12, y: -(y) + 0.1, transform: 'scale(1 -1)'}, g, p.name);
      }
    }
    this.layer = el('g', {id: 'live'}, g);
    for (const r of this.robots.values()) r.g = null;
    this.robots.forEach((r, name) => this.pose(name, r.pose, r.task));
  }

  pose(name, pose, task) {
    let r = this.robots.get(name);
    if (!r) { r = {g: null}; this.robots.set(name, r); }
    r.pose = pose;
    if (task !== undefined) r.task = task;
    if (!this.layer || !pose) return;
    if (!r.g) {
      r.g = el('g', {class: 'robot-mark', 'data-robot': name}, this.layer);
      el('circle', {class: 'robot', r: 0.25}, r.g);
      el('line', {class: 'heading', x1: 0, y1: 0, x2: 0.4, y2: 0}, r.g);
      r.label = el('text', {class: 'robot-label', x: 0.3, y: -0.3, transform: 'scale(1 -1)'}, r.g);
    }
    const deg = pose.theta * 180 / Math.PI;
    r.g.setAttribute('transform', `translate(${pose.x} ${pose.y})`);
    r.g.querySelector('line').setAttribute('transform', `rotate(${deg})`);
    r.g.setAttribute('data-x', pose.x.toFixed(2));
    r.g.setAttribute('data-y', pose.y.toFixed(2));
    r.g.setAttribute("data-updates", String(Number(r.g.getAttribute("data-updates") || 0) + 1));
    r.label.textContent = name + (r.task ? ' · ' + r.task : '');
  }

  alarm(from, x, y) {
    if (!this.layer) return;
    el('circle', {class: 'alarm', cx: x, cy: y, r: 0.3, 'data-from': from}, this.layer);
  }
}
