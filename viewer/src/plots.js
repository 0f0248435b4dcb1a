// The run's curves beside the 3-D view (uPlot): one chart per group of columns (positions
// against their references, velocities, torques, energies, the Lyapunov function, ...), each
// with a vertical cursor at the time shown.
import uPlot from 'uplot';
import { float32 } from './decode.js';

// distinct colours for up to a dozen series, then repeated
const kColors = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2',
                 '#7f7f7f', '#bcbd22', '#17becf', '#393b79', '#637939'];

// the series of one group: references dashed in the colour of the joint they belong to
function series(columns, group) {
  const out = [{ label: 't, s' }];
  group.columns.forEach((c, k) => {
    const colour = kColors[(c.color ?? k) % kColors.length];
    out.push({ label: columns[c.index], stroke: colour, width: 1.2, dash: c.dashed ? [5, 4] : [] });
  });
  return out;
}

// a plugin drawing the cursor line at the time held in state.t
function cursorPlugin(state) {
  return {
    hooks: {
      draw: [(u) => {
        const x = u.valToPos(state.t, 'x', true);
        const ctx = u.ctx;
        ctx.save();
        ctx.setLineDash([]);
        ctx.strokeStyle = '#000';
        ctx.lineWidth = 1.5;
        ctx.beginPath();
        ctx.moveTo(x, u.bbox.top);
        ctx.lineTo(x, u.bbox.top + u.bbox.height);
        ctx.stroke();
        ctx.restore();
      }],
    },
  };
}

// every chart of the run into `container`; returns the function that moves their cursors
export function addPlots(container, run, times) {
  const state = { t: times[0] };
  const values = run.curves.map((b64) => float32(b64));
  const width = Math.max(container.clientWidth - 20, 300);
  const charts = run.groups.map((group) => {
    const div = document.createElement('div');
    div.className = 'chart';
    container.appendChild(div);
    const data = [times, ...group.columns.map((c) => values[c.index])];
    const opts = {
      title: group.title, width, height: 170, plugins: [cursorPlugin(state)],
      series: series(run.columns, group), legend: { show: group.columns.length <= 16, live: false },
      scales: { x: { time: false } }, cursor: { drag: { x: false, y: false } },
    };
    return new uPlot(opts, data, div);
  });
  return (t) => { state.t = t; charts.forEach((c) => c.redraw(false, false)); };
}
