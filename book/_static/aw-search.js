// Search results quote the pages' text, TeX included: typeset it as the pages themselves are.
document.addEventListener("DOMContentLoaded", () => {
  const results = document.getElementById("search-results");
  if (!results || !window.MathJax) return;
  let pending = null;
  const observer = new MutationObserver(() => {
    clearTimeout(pending);
    pending = setTimeout(async () => {
      observer.disconnect();
      await MathJax.startup.promise;
      await MathJax.typesetPromise([results]);
      observer.observe(results, {childList: true, subtree: true});
    }, 100);
  });
  observer.observe(results, {childList: true, subtree: true});
});
