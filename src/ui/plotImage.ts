/** Plotly's image export, which the lab's declaration of Plotly (src/types.d.ts) leaves out. */
interface PlotlyImages {
  /** The figure as a data URL: PNG (base64) or SVG (URL-encoded markup). */
  toImage(
    element: HTMLElement,
    options: { format: 'png' | 'svg'; width: number; height: number; scale?: number },
  ): Promise<string>;
}

/** A PNG is drawn at twice the plot's CSS size, sharp on a projector and in a printed handout. */
const PNG_SCALE = 2;
const SVG_NS = 'http://www.w3.org/2000/svg';

function loadImage(url: string): Promise<HTMLImageElement> {
  return new Promise((resolve, reject) => {
    const image = new Image();
    image.onload = () => resolve(image);
    image.onerror = () => reject(new Error('the plot image could not be read'));
    image.src = url;
  });
}

function canvasBlob(canvas: HTMLCanvasElement): Promise<Blob> {
  return new Promise((resolve, reject) =>
    canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('the canvas gave no image'))), 'image/png'),
  );
}

/**
 * A plot as a PNG or an SVG file, the way the page shows it. Plotly draws the figure; an event
 * scatter's points are not in it (the page paints them on a canvas over the axes, see
 * pointCloud.ts), so that canvas is laid over the image at its place: a Poincaré map exported
 * without its points would be a wrong picture. In an SVG the points come as one embedded image.
 */
export async function plotImage(element: HTMLElement, format: 'png' | 'svg'): Promise<Blob> {
  const Plotly = (await import('plotly.js-basic-dist-min')).default as unknown as PlotlyImages;
  if (!element.classList.contains('js-plotly-plot')) throw new Error('the plot is not drawn yet');
  const width = element.clientWidth;
  const height = element.clientHeight;
  const layer = element.querySelector<HTMLCanvasElement>('canvas.point-layer');
  const place = layer
    ? {
        left: Number.parseFloat(layer.style.left) || 0,
        top: Number.parseFloat(layer.style.top) || 0,
        width: Number.parseFloat(layer.style.width) || 0,
        height: Number.parseFloat(layer.style.height) || 0,
      }
    : null;
  if (format === 'svg') {
    const url = await Plotly.toImage(element, { format: 'svg', width, height });
    const markup = decodeURIComponent(url.slice(url.indexOf(',') + 1));
    // Parsed as XML and serialized back: nothing in it runs or joins the page.
    const svg = new DOMParser().parseFromString(markup, 'image/svg+xml');
    if (layer && place && place.width > 0) {
      const points = svg.createElementNS(SVG_NS, 'image');
      for (const [name, value] of Object.entries(place))
        points.setAttribute(name === 'left' ? 'x' : name === 'top' ? 'y' : name, String(value));
      points.setAttribute('href', layer.toDataURL('image/png'));
      svg.documentElement.append(points);
    }
    return new Blob([new XMLSerializer().serializeToString(svg)], { type: 'image/svg+xml' });
  }
  const url = await Plotly.toImage(element, { format: 'png', width, height, scale: PNG_SCALE });
  const figure = await loadImage(url);
  const canvas = document.createElement('canvas');
  canvas.width = figure.naturalWidth;
  canvas.height = figure.naturalHeight;
  const context = canvas.getContext('2d');
  if (!context) throw new Error('this browser cannot draw on a canvas');
  context.drawImage(figure, 0, 0);
  if (layer && place && place.width > 0) {
    const scale = canvas.width / width;
    context.drawImage(layer, place.left * scale, place.top * scale, place.width * scale, place.height * scale);
  }
  return canvasBlob(canvas);
}
