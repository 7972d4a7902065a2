// A classic script, so that it runs where the page's modules cannot: opened as a file, the browser
// refuses module scripts, stylesheets and workers, and the page would stay blank. It says so, and
// how to serve the lab. (The one UI text outside src/ui/strings.ts: no module can load here.)
if (window.location.protocol === 'file:') {
  var notice = document.createElement('div');
  notice.setAttribute('role', 'alert');
  notice.setAttribute('data-testid', 'file-notice');
  notice.style.cssText = 'font: 20px/1.5 system-ui, sans-serif; max-width: 40em; margin: 2em auto; padding: 0 1em';
  notice.textContent =
    'SimLab cannot run from a file: the browser refuses its scripts and workers there. ' +
    'Serve it over http instead: in the project, run `npm run build && npm run preview` and open ' +
    'http://127.0.0.1:4173/, or serve the built dist/ folder with any static server ' +
    '(for example `python3 -m http.server` inside it).';
  document.getElementById('app').replaceChildren(notice);
}
