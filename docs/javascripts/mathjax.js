// MathJax 2.7 served by the site itself (docs_build/hooks.py copies it to javascripts/mathjax/): no network.
// Notebook pages load it in their own header; every other page loads it here.
(function () {
  if (window.MathJax) { return; }
  var script = document.createElement("script");
  script.src = new URL("mathjax/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full,local/ipclab",
                       document.currentScript.src).href;
  document.head.appendChild(script);
})();
